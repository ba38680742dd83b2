// The object catalog: the known objects with their meshes and the metadata the pipeline needs
// (symmetry, support type, grasps, proximity region). Read from a catalog JSON file or a BOP
// models/ folder; immutable once loaded.
//
// ---- Catalog JSON format ------------------------------------------------------------------------
//   {
//     "objects": [
//       {
//         "id": 3,                      // integer >= 1, unique in the file (required)
//         "name": "bowl",               // optional; default "obj_000003"
//         "mesh": "bowl.ply",           // required; relative to the JSON file's folder, or absolute;
//                                       // any format assimp reads (PLY, OBJ, STL, glTF, ...)
//         "unit_scale": 0.001,          // metres per mesh unit; optional, default 1; finite, > 0
//         "symmetry": "none",           // or {"continuous_axis": [0, 0, 1]}  (through the origin)
//                                       // or {"discrete": [[16 numbers], ...]}: row-major 4x4
//                                       //    object_from_object transforms, translation in MESH
//                                       //    units (scaled by unit_scale); identity entries dropped
//         "support": "in",              // "none" (default) | "on" (things stand on it) | "in"
//         "grasps": [                   // optional; object_from_gripper, gripper z = approach,
//           {"p": [0, 0, 0.05], "q": [0, 1, 0, 0]}   // x = across the fingers; p in metres,
//         ],                                        // q = w, x, y, z (renormalised)
//         "proximity": {                // optional: the region that defines "near"
//           "shape": "cylinder",        // "cylinder" (size = radius, radius, height) | "box"
//           "size": [0.1, 0.1, 0.08],   //   (size = full extents x, y, z); metres, > 0
//           "pose": {"p": [0, 0, 0.04], "q": [1, 0, 0, 0]}  // object_from_region (its centre);
//         }                                                 // optional, default identity
//       }
//     ]
//   }
// Unknown keys are errors (typos should not pass silently) except "comment", allowed anywhere.
// Errors name the file and the JSON path of the field, e.g.
//   "catalog.json: objects[2].unit_scale: must be > 0 (got -1)".
//
// ---- BOP models folder --------------------------------------------------------------------------
// models_info.json (keys = object ids; "symmetries_discrete": row-major 4x4 in millimetres,
// "symmetries_continuous": [{"axis": [..], "offset": [..]}], optional "name") next to
// obj_XXXXXX.ply in millimetres: unit_scale 0.001, support none, no grasps, no proximity region,
// name "obj_XXXXXX" unless models_info gives one. A continuous symmetry wins over discrete ones
// (both are kept); the continuous offset (mm) is a point on the axis (model/bop_symmetries.hpp).
#pragma once

#include "core/pose.hpp"
#include "model/mesh.hpp"

#include <optional>
#include <string>
#include <vector>

namespace srp {

enum class Symmetry { None = SRP_SYMMETRY_NONE, Discrete = SRP_SYMMETRY_DISCRETE, Continuous = SRP_SYMMETRY_CONTINUOUS };
enum class Support { None = SRP_SUPPORT_NONE, On = SRP_SUPPORT_ON, In = SRP_SUPPORT_IN };

// A region attached to an object's frame that defines "near" (the paper's virtual object).
struct ProximityRegion {
  enum class Shape { Box, Cylinder } shape = Shape::Cylinder;
  Pose object_from_region = Pose::Identity();
  Eigen::Vector3d size{0, 0, 0};  // Box: full extents x, y, z; Cylinder: radius, radius, height
};

struct ObjectModel {
  int id = 0;
  std::string name;
  std::string mesh_path;  // resolved path
  double unit_scale = 1.0;
  Symmetry symmetry = Symmetry::None;
  Eigen::Vector3d symmetry_axis{0, 0, 1};
  Eigen::Vector3d symmetry_axis_point{0, 0, 0};  // a point on the continuous axis (object frame)
  std::vector<Pose> symmetries;  // discrete, identity excluded
  Support support = Support::None;
  std::vector<Pose> grasps;      // object_from_gripper
  std::optional<ProximityRegion> proximity;
  Mesh mesh;                     // full detail, metres
  std::vector<Mesh> lods;        // simplified, finest first
  Eigen::AlignedBox3d bbox;
  double diameter = 0;

  // lod 0 = full mesh; k >= 1 = lods[k - 1], clamped to the coarsest.
  const Mesh& mesh_at_lod(int lod) const {
    if (lod <= 0 || lods.empty()) return mesh;
    return lods[size_t(std::min<int>(lod, int(lods.size())) - 1)];
  }
};

struct CatalogOptions {
  // One LOD per non-zero entry, sorted finest (largest) first, so every object of a catalog has the
  // same number of LODs whatever its size: a target at or above the previous level's triangle
  // count yields a copy of that level (a 200-triangle box keeps 200 at every level).
  std::vector<size_t> lod_triangles{1000, 300};
};

class Catalog {
 public:
  std::vector<ObjectModel> objects;

  // Index of the object with this id, or -1.
  int index_of(int id) const;
  const ObjectModel* find(int id) const {
    const int i = index_of(id);
    return i < 0 ? nullptr : &objects[size_t(i)];
  }
};

// Loads a catalog JSON file or a BOP models folder (a directory with models_info.json, or the
// models_info.json file itself). Throws srp::Error naming the file and field.
Catalog load_catalog(const std::string& path, const CatalogOptions& options = {});
Catalog load_catalog_json(const std::string& json_path, const CatalogOptions& options = {});
Catalog load_bop_models(const std::string& directory, const CatalogOptions& options = {});

// Fills bbox, diameter and LODs from the mesh; validates it.
void finish_object(ObjectModel& object, const CatalogOptions& options);

// Shared by the JSON and BOP loaders: a symmetry transform from 16 row-major numbers whose
// translation is in mesh units (scaled to metres by unit_scale). The last row must be 0 0 0 1 and
// the 3x3 part a rotation to 1e-2 (rounded file values), which is then re-orthonormalised.
// `where` names the file and field in errors (SRP_E_FORMAT).
Pose symmetry_from_rowmajor(const double m[16], double unit_scale, const std::string& where);
// A grasp in the catalog's convention (object_from_gripper): TCP at `p`, gripper z along
// `approach`, x across the fingers (`across` made orthogonal to the approach).
Pose grasp_frame(const Eigen::Vector3d& p, const Eigen::Vector3d& approach, const Eigen::Vector3d& across);
// True when `pose` is the identity to within `tolerance` (rotation entries and metres).
bool is_identity_pose(const Pose& pose, double tolerance = 1e-6);

}  // namespace srp
