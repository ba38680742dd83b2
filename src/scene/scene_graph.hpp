// The paper's axiomatic scene graph from object poses ("Scene Graph Structure"): the table as root,
// one node per scene object, one virtual node per proximity pair; relations exist(o), clear(o),
// on(a, b), in(a, b) (b convex / concave per the catalog's support type), has(p, v), in(v, c).
//
// Support (paper heuristics, then geometry):
//  1. Gravity and the table plane come from scene.camera_from_table. Without it they are estimated:
//     up = the normalised sum of the objects' z axes (the catalog's upright axis), the plane through
//     the lowest object vertex along it (documented fallback; a RANSAC plane on the depth image is
//     the better estimate and is left to the perception side, which has the depth).
//  2. An object is a support candidate ("supported by another object") when an object axis is
//     within `axis_tolerance_deg` of gravity and z_c - h_table > 0.5 h + table_tolerance (z_c, h:
//     centre and height of its transformed mesh along gravity — the paper's rule with the bounding
//     box taken from the actual mesh), or when no axis is aligned.
//  3. Candidates are visited by increasing z_c; the supporter is the already-placed object with a
//     support type (on/in) whose projected top region overlaps the child's projected bottom region
//     most (mesh footprints: convex hulls of the vertices within `footprint_band` of the bottom/top)
//     AND whose mesh lies within `contact_tolerance` of the child's (FCL distance). Equal overlaps
//     (a mug inside both a bowl's and a tray's outline) go to the supporter standing higher.
//  4. No touching supporter: the child rests on the table if its bottom is within
//     `contact_tolerance` of the plane, else it is unsupported (listed in `notes`, and planning
//     treats it as on the table). Objects merely close but not touching are never `on`.
// Proximity ("near"): see proximity.hpp.
#pragma once

#include "core/scene.hpp"
#include "model/catalog.hpp"
#include "scene/object_geometry.hpp"

#include <string>
#include <utility>
#include <vector>

namespace srp::scene {

enum class Relation { On, In, Has, InRegion };  // InRegion: in(virtual, child)
const char* relation_name(Relation r);           // "on", "in", "has", "in"

struct NearRule {
  bool enabled = true;
  bool use_regions = true;        // a parent's catalog ProximityRegion decides when it has one
  double distance_factor = 1.2;   // else near if centroid distance (table plane) < f (r1 + r2)
  std::vector<std::pair<int, int>> declared;  // (parent object id, child object id), always near
};

struct SceneGraphOptions {
  double contact_tolerance = 0.01;  // metres
  double table_tolerance = 0.003;   // metres above the plane still counted as resting on it
  double axis_tolerance_deg = 10;
  double footprint_band = 0.01;     // metres
  int lod = 1;                      // catalog mesh level for footprints and contact checks
  NearRule near;
};

struct GraphNode {
  enum class Kind { Table, Object, Virtual } kind = Kind::Object;
  int instance = -1;   // index in Scene::objects (objects), -1 otherwise
  int object_id = 0;   // catalog id (objects; the parent's id for a virtual node)
  std::string name;    // catalog name, "table", or "v_<parent>_<child>"
  int parent = -1;     // virtual nodes: the node that has it
  int child = -1;      // virtual nodes: the node that lies in it
  bool clear = true;   // objects: nothing on or in it
  bool supported = true;  // objects: false when unsupported (see rule 4)
};

struct GraphEdge {
  Relation relation = Relation::On;
  int from = 0, to = 0;         // on(from, to), in(from, to), has(from, to), in(from=virtual, to=child)
  double distance = 0;          // FCL contact distance for on/in above an object; 0 otherwise
};

struct SceneGraph {
  std::vector<GraphNode> nodes;  // [0] = table, then objects in scene order, then virtual nodes
  std::vector<GraphEdge> edges;
  std::vector<ObjectGeometry> geometry;  // per scene object, table frame
  Pose camera_from_table = Pose::Identity();
  bool table_estimated = false;
  std::vector<std::string> notes;        // unsupported objects, fallbacks used

  int node_of_instance(int instance) const { return instance + 1; }
  // Node index of the supporter of object node `n` (0 = table), or -1 when unsupported.
  int supporter_of(int n) const;
  // The relation list as text: exist(bowl), clear(mug), on(mug,plate), has(bowl,v_bowl_mug), ...
  std::vector<std::string> relation_strings() const;
};

// Throws srp::Error: SRP_E_NOT_FOUND (object id not in the catalog), SRP_E_INVALID_ARG (duplicate
// object ids, a non-finite pose, bad options), each naming the object index and field.
SceneGraph build_scene_graph(const Catalog& catalog, const Scene& scene, const SceneGraphOptions& options = {});

// The scene's pose checks shared with the C API: finite, ids known and unique.
void validate_scene(const Catalog& catalog, const Scene& scene, const std::string& what);

}  // namespace srp::scene
