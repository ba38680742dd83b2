#include "srp_handles.hpp"

#include <vector>

namespace srp_ros {

void check(srp_status status, const std::string& what) {
  if (status == SRP_OK) return;
  throw Error(what + ": " + srp_status_str(status) + ": " + srp_last_error(), status);
}

Catalog load_catalog(const std::string& path, const std::string& scratch_dir) {
  srp_catalog* c = nullptr;
  if (path == "tableware")
    check(srp_tableware_write(scratch_dir.c_str(), &c), "writing the tableware catalog into " + scratch_dir);
  else
    check(srp_catalog_load(path.c_str(), nullptr, &c), "loading the catalog " + path);
  return Catalog(c);
}

Robot load_robot(const std::string& config_path) {
  srp_robot* r = nullptr;
  check(srp_robot_load(config_path.c_str(), &r), "loading the robot " + config_path);
  return Robot(r);
}

Scene load_scene(const std::string& json_path) {
  srp_scene* s = nullptr;
  check(srp_scene_load_json(json_path.c_str(), &s), "loading the scene " + json_path);
  return Scene(s);
}

namespace {

template <class T, class Fn>
std::string text_of(const T* handle, Fn getter, const char* what) {
  size_t needed = 0;
  const srp_status first = getter(handle, nullptr, 0, &needed);
  if (first != SRP_OK && first != SRP_E_BUFFER_TOO_SMALL) check(first, what);
  std::vector<char> buf(needed);
  check(getter(handle, buf.data(), buf.size(), &needed), what);
  return std::string(buf.data());
}

}  // namespace

std::string scene_json(const srp_scene* scene) { return text_of(scene, srp_scene_to_json, "srp_scene_to_json"); }
std::string graph_json(const srp_scene_graph* g) { return text_of(g, srp_scene_graph_to_json, "srp_scene_graph_to_json"); }
std::string graph_dot(const srp_scene_graph* g) { return text_of(g, srp_scene_graph_to_dot, "srp_scene_graph_to_dot"); }

SceneGraph build_graph(const srp_catalog* catalog, const srp_scene* scene) {
  srp_scene_graph* g = nullptr;
  check(srp_scene_graph_build(catalog, scene, nullptr, &g), "srp_scene_graph_build");
  return SceneGraph(g);
}

}  // namespace srp_ros
