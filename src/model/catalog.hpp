// The object catalog: the known objects with their meshes and the metadata the pipeline needs
// (symmetry, support type, grasps, proximity region). Read from a catalog JSON file or a BOP
// models/ folder; immutable once loaded.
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

}  // namespace srp
