// libsrp's C handles for the ROS nodes: owning pointers with the matching srp_*_destroy, and
// check(), which turns a failed status into an exception carrying srp_last_error(). The nodes use
// the C ABI only (include/srp/srp.h).
#pragma once

#include <srp/srp.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace srp_ros {

// A failed libsrp call: "what: SRP_E_...: srp_last_error()".
class Error : public std::runtime_error {
 public:
  Error(const std::string& message, srp_status status) : std::runtime_error(message), status_(status) {}
  srp_status status() const { return status_; }

 private:
  srp_status status_;
};

// Throws Error when status is not SRP_OK.
void check(srp_status status, const std::string& what);

template <class T, void (*Destroy)(T*)>
struct Deleter {
  void operator()(T* p) const { Destroy(p); }
};
template <class T, void (*Destroy)(T*)>
using Handle = std::unique_ptr<T, Deleter<T, Destroy>>;

using Catalog = Handle<srp_catalog, srp_catalog_destroy>;
using Scene = Handle<srp_scene, srp_scene_destroy>;
using SceneGraph = Handle<srp_scene_graph, srp_scene_graph_destroy>;
using Robot = Handle<srp_robot, srp_robot_destroy>;
using TaskPlan = Handle<srp_task_plan, srp_task_plan_destroy>;
using Detector = Handle<srp_detector, srp_detector_destroy>;
using Detections = Handle<srp_detections, srp_detections_destroy>;
using SimRobot = Handle<srp_sim_robot, srp_sim_robot_destroy>;
using ExecutionReport = Handle<srp_execution_report, srp_execution_report_destroy>;

// "tableware" writes the built-in set into scratch_dir and loads it; anything else is a catalog
// JSON file or a BOP models folder.
Catalog load_catalog(const std::string& path, const std::string& scratch_dir);
Robot load_robot(const std::string& config_path);
Scene load_scene(const std::string& json_path);

// The (buf, capacity, needed) getters as strings.
std::string scene_json(const srp_scene* scene);
std::string graph_json(const srp_scene_graph* graph);
std::string graph_dot(const srp_scene_graph* graph);
SceneGraph build_graph(const srp_catalog* catalog, const srp_scene* scene);

}  // namespace srp_ros
