#include "scene_messages.hpp"

#include "srp_handles.hpp"

#include <filesystem>
#include <map>

namespace srp_ros {

namespace {

srp_object_info info_of(const srp_catalog* catalog, int32_t object_id) {
  int32_t index = 0;
  check(srp_catalog_find(catalog, object_id, &index), "srp_catalog_find");
  srp_object_info info{};
  info.struct_size = sizeof info;
  check(srp_catalog_object_info(catalog, index, &info), "srp_catalog_object_info");
  return info;
}

std::vector<srp_object_pose> objects_of(const srp_scene* scene) {
  int32_t n = 0;
  check(srp_scene_count(scene, &n), "srp_scene_count");
  std::vector<srp_object_pose> out(static_cast<size_t>(n));
  for (int32_t i = 0; i < n; ++i) check(srp_scene_get(scene, i, &out[size_t(i)]), "srp_scene_get");
  return out;
}

}  // namespace

geometry_msgs::Pose pose_msg(const srp_pose& p) {
  geometry_msgs::Pose m;
  m.position.x = p.p[0];
  m.position.y = p.p[1];
  m.position.z = p.p[2];
  m.orientation.w = p.q[0];
  m.orientation.x = p.q[1];
  m.orientation.y = p.q[2];
  m.orientation.z = p.q[3];
  return m;
}

geometry_msgs::Transform transform_msg(const srp_pose& p) {
  geometry_msgs::Transform t;
  t.translation.x = p.p[0];
  t.translation.y = p.p[1];
  t.translation.z = p.p[2];
  t.rotation = pose_msg(p).orientation;
  return t;
}

srp_pose pose_of(const geometry_msgs::Transform& t) {
  return srp_pose{{t.translation.x, t.translation.y, t.translation.z},
                  {t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z}};
}

geometry_msgs::PoseArray pose_array_of(const srp_scene* scene, const std_msgs::Header& header) {
  geometry_msgs::PoseArray a;
  a.header = header;
  for (const auto& o : objects_of(scene)) a.poses.push_back(pose_msg(o.camera_from_object));
  return a;
}

visualization_msgs::MarkerArray markers_of(const srp_catalog* catalog, const srp_scene* scene,
                                           const std_msgs::Header& header, const std::string& ns) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.header = header;
  clear.ns = ns;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  int id = 0;
  for (const auto& o : objects_of(scene)) {
    const srp_object_info info = info_of(catalog, o.object_id);
    visualization_msgs::Marker m;
    m.header = header;
    m.ns = ns;
    m.id = id++;
    m.type = visualization_msgs::Marker::MESH_RESOURCE;
    m.action = visualization_msgs::Marker::ADD;
    m.pose = pose_msg(o.camera_from_object);
    m.scale.x = m.scale.y = m.scale.z = info.unit_scale;
    // A colour per catalog id, so the same object keeps its colour from frame to frame.
    m.color.r = float(0.3 + 0.7 * ((o.object_id * 37) % 11) / 10.0);
    m.color.g = float(0.3 + 0.7 * ((o.object_id * 53) % 7) / 6.0);
    m.color.b = float(0.3 + 0.7 * ((o.object_id * 71) % 5) / 4.0);
    m.color.a = 1.0f;
    m.mesh_resource = "file://" + std::filesystem::absolute(info.mesh_path).string();
    m.text = info.name;
    out.markers.push_back(m);
  }
  return out;
}

std::vector<geometry_msgs::TransformStamped> transforms_of(const srp_catalog* catalog, const srp_scene* scene,
                                                           const std_msgs::Header& header, const std::string& prefix) {
  std::vector<geometry_msgs::TransformStamped> out;
  std::map<std::string, int> seen;
  for (const auto& o : objects_of(scene)) {
    const std::string name = info_of(catalog, o.object_id).name;
    geometry_msgs::TransformStamped t;
    t.header = header;
    t.child_frame_id = prefix + name + "_" + std::to_string(seen[name]++);
    t.transform = transform_msg(o.camera_from_object);
    out.push_back(t);
  }
  return out;
}

std::vector<std::string> relations_of(const srp_scene_graph* graph) {
  int32_t nodes = 0, edges = 0;
  check(srp_scene_graph_node_count(graph, &nodes), "srp_scene_graph_node_count");
  check(srp_scene_graph_edge_count(graph, &edges), "srp_scene_graph_edge_count");
  std::vector<srp_graph_node> node(static_cast<size_t>(nodes));
  for (int32_t i = 0; i < nodes; ++i) {
    node[size_t(i)].struct_size = sizeof(srp_graph_node);
    check(srp_scene_graph_node(graph, i, &node[size_t(i)]), "srp_scene_graph_node");
  }
  std::vector<std::string> out;
  for (int32_t i = 0; i < edges; ++i) {
    srp_graph_edge e{};
    check(srp_scene_graph_edge(graph, i, &e), "srp_scene_graph_edge");
    const std::string from = node[size_t(e.from)].name, to = node[size_t(e.to)].name;
    if (e.relation == SRP_REL_ON) out.push_back("on(" + from + "," + to + ")");
    else if (e.relation == SRP_REL_IN) out.push_back("in(" + from + "," + to + ")");
    else if (e.relation == SRP_REL_IN_REGION) {
      const srp_graph_node& region = node[size_t(e.from)];
      out.push_back("near(" + std::string(node[size_t(region.parent)].name) + "," + to + ")");
    }
  }
  return out;
}

}  // namespace srp_ros
