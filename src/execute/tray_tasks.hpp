// The end-to-end tray-setting demonstration (the paper's experiment, in simulation): five goal
// arrangements of the built-in tableware (stacking and proximity, 4-5 objects with the tray), each
// from two cluttered starts. Per task: the goal scene is rendered from the robot's head camera and
// estimated with DIGEST; so is the start; the task and motion are planned from the estimate,
// executed closed loop on the simulated robot (re-perceiving after each place), and the final
// scene is estimated again and its graph checked against the goal's relations.
//
// Detections: the simulator's true visible boxes (its label image) stand in for a detector; the
// labels only name the box's class and the estimation is DIGEST on the depth.
#pragma once

#include "execute/closed_loop.hpp"
#include "execute/sim_robot.hpp"
#include "execute/task_verdict.hpp"
#include "motion/robot_model.hpp"
#include "sim/scene_gen.hpp"

#include <string>
#include <vector>

namespace srp::execute {

struct TrayTask {
  std::string name;
  std::string goal_family, start_family;  // generated tasks (task_suite.hpp); empty for the built-in ones
  std::vector<sim::PlacedObject> goal;   // table frame
  std::vector<sim::PlacedObject> start;  // the same objects, the tray where the goal has it
};

// 5 goals x 2 starts: the non-tray objects scattered (seeded) around the tray, where the robot,
// standing where its config says, reaches their centres from above (motion/workspace.hpp) and its
// head camera (at home) sees their middles (in_view).
std::vector<TrayTask> builtin_tray_tasks(const Catalog& catalog, const motion::RobotModel& robot, uint64_t seed = 1);

// True when the points `radius` around (x, y) at the table top and `height` above it all project
// into the image, `margin_px` inside its border.
bool in_view(const Camera& camera, const Pose& camera_from_table, const Eigen::Vector2d& xy, double radius, double height,
             double margin_px);

// The scatter region of the cluttered starts (table frame): the table's front part, the robot's side.
Eigen::AlignedBox2d start_region();

struct TrayTaskOptions {
  EstimateOptions estimate;  // perception of goal, start and end scenes
  ExecuteOptions execute;
  // true: plan from the simulator's true goal and start scenes and re-observe its true scene after
  // each place (no perception anywhere); false: DIGEST perceives the goal, the start, each step and
  // the end.
  bool true_poses = false;
  VerdictOptions verdict;
  TrayTaskOptions() {
    estimate.mode = PoseMode::ThreeDof;
    estimate.free_height = true;  // tableware stands upright, but on and in each other
    estimate.particles = 250;
    estimate.iterations = 200;
    estimate.threads = 0;
  }
};

struct TrayTaskResult {
  std::string name;
  bool success = false;          // every goal relation holds in the estimated final scene
                                 // (true_poses: in the true final scene)
  bool true_success = false;     // the verdict in the simulator's true final scene: the goal
                                 // relations hold and every object rests as in the goal
  TaskVerdict verdict;
  std::vector<std::string> goal_relations, start_relations, final_relations;  // estimated graphs
  std::vector<std::string> missing;  // goal relations missing from the estimated final graph
  int steps = 0, replans = 0;
  std::vector<StepReport> executed;        // every executed step, replans included
  std::vector<std::string> planning_notes; // why task-and-motion planning replanned before execution
  std::string message;           // why the execution stopped, else "": it can stop on a deviation
                                 // (no replans left) that the final estimate no longer shows, and the
                                 // task still succeeds by its relations
  double perception_s = 0, planning_s = 0, execution_s = 0;
  Observation goal_view, start_view, final_view;  // for pictures
  Scene goal_scene, start_scene, final_scene;     // as perceived (true_poses: the true scenes)
  Scene true_final_scene;                         // the simulator's
};

// A task from two scenes of the same objects (each with camera_from_table): the poses are taken
// in each scene's table frame. Throws SRP_E_INVALID_ARG naming the scene that lacks a table frame
// or an object the other does not have.
TrayTask tray_task_from_scenes(const std::string& name, const Scene& goal, const Scene& start);
// The objects as a scene seen by `camera` from camera_from_table (for scene JSON files).
Scene scene_of_placed(const std::vector<sim::PlacedObject>& objects, const Camera& camera, const Pose& camera_from_table);

TrayTaskResult run_tray_task(const motion::RobotModel& robot, const Catalog& catalog, const TrayTask& task,
                             const TrayTaskOptions& options);

// DIGEST on one observation with the given boxes as detections (one per labelled instance with
// at least 40 visible pixels; label i is the object ids[i], the simulated world's object order): the estimated scene in the observation's camera,
// unsupported estimates lowered onto their supports and the objects of `ids` that no box shows
// explained as hidden under others where they can be (perceive/scene_consistency.hpp).
Scene estimate_observation(const Catalog& catalog, const Observation& view, const std::vector<int>& ids,
                           const EstimateOptions& options);

}  // namespace srp::execute
