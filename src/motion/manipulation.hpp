// Motion for a task plan: each pick becomes transit -> pre-grasp, a straight approach, close +
// attach, a straight lift; each place becomes transit (carrying) -> pre-place above the chosen
// resting pose, a straight descent, open + release, a straight retreat along the approach axis.
// Transits are OMPL paths (RRTConnect, shortcut), smoothed by CHOLMOD least squares and
// time-parameterised; straight moves are IK along the Cartesian line. All in the table frame of the
// initial scene; the robot stands at robot.table_from_base unless the options say otherwise.
//
// Grasp choice: the catalog's grasps (or generated ones, grasps.hpp), approaches from above first;
// the first whose pre-grasp and grasp have collision-free IK, whose approach and lift are feasible
// and whose transit is found wins. During approach, grasp and lift the gripper may touch the target
// and its supporter (or the table), and the target may touch what it touches already (neighbours it
// overlaps in an estimated scene); everything else must stay clear by the padding.
// Place choice: place_poses.hpp's candidates in their documented order; the first whose resting
// pose is collision-free (on the table: with table_place_clearance to spare), satisfies the
// relation in the scene graph and is reachable wins.
#pragma once

#include "core/scene.hpp"
#include "motion/collision_world.hpp"
#include "motion/kinematics.hpp"
#include "motion/path_smoothing.hpp"
#include "motion/place_poses.hpp"
#include "motion/trajectory.hpp"
#include "scene/rearrange.hpp"

#include <optional>
#include <string>
#include <vector>

namespace srp::motion {

struct ManipulationOptions {
  double approach_distance = 0.10;  // pre-grasp / retreat offset along the approach axis (m)
  double lift_distance = 0.10;      // straight lift after grasping, descent before releasing (m)
  double release_clearance = 0.005; // the object is released this far above its resting pose (m)
  double padding = 0.005;           // robot collision shapes grown by this (m)
  double table_size_x = 1.2, table_size_y = 0.8;  // the table slab, centred on the table origin
  std::optional<Pose> table_from_base;            // default: the robot config's
  int place_candidates = 120;
  double table_place_clearance = 0.01;  // a place on the table keeps this far from other objects (m)
  double velocity_scale = 1.0;      // fraction of the URDF velocity limits
  bool return_home = true;          // a last transit back to the home configuration
  std::optional<Eigen::VectorXd> start;  // the arm's configuration at the start; default home
  PathPlannerOptions planner;
  SmoothingOptions smoothing;
  IkOptions ik;
};

struct MotionSegment {
  enum class Kind { Transit, Approach, Lift, Descend, Retreat, Home } kind = Kind::Transit;
  Trajectory trajectory;
  enum class Gripper { Keep, Close, Open } gripper_after = Gripper::Keep;
  bool smoothed = false;  // transits: CHOLMOD smoothing was kept (else the shortcut path)
  std::vector<int> touch; // scene objects (or -1 = the table) the gripper and held object may touch
};
const char* segment_kind_name(MotionSegment::Kind kind);

struct ActionMotion {
  bool pick = true;
  int instance = -1;                           // scene object index
  Pose object_from_tcp = Pose::Identity();     // the grasp (picks and places: the held grasp)
  int grasp_index = -1;                        // catalog grasp index, -1 when generated
  Pose table_from_object = Pose::Identity();   // places: the resting pose chosen
  std::vector<MotionSegment> segments;
  double planning_seconds = 0;
};

class ManipulationPlanner {
 public:
  // `initial` must have camera_from_table. The models must outlive the planner.
  ManipulationPlanner(const RobotModel& robot, const Catalog& catalog, const Scene& initial, const ManipulationOptions& options);
  ~ManipulationPlanner();

  // Each throws SRP_E_NO_SOLUTION with the reason (no reachable grasp, no feasible place, ...) and
  // then leaves the state unchanged; on success the state advances (arm, held object, poses).
  ActionMotion plan_pick(int instance);
  ActionMotion plan_place(int instance, const PlaceTarget& target, const std::optional<Pose>& preferred);
  // A task-plan step: picks and places of the built-in domain (scene/rearrange.hpp's PlanStep).
  // `goal` (optional) gives the preferred place pose relative to the target.
  ActionMotion plan_step(const scene::PlanStep& step, const Scene* goal);
  MotionSegment plan_home();

  // The planning state (arm, held object, object poses), to roll back after a failed action.
  struct State {
    Eigen::VectorXd q;
    int held = -1;
    Pose tcp_from_held = Pose::Identity();
    std::vector<Pose> poses;
  };
  State state() const;
  void restore(const State& state);

  const Eigen::VectorXd& configuration() const;
  int held() const;  // scene object index, -1 when the hand is empty
  // The scene as it will be after the planned actions (table frame: camera_from_table = identity
  // is NOT used; the initial camera and table pose are kept).
  Scene current_scene() const;
  CollisionWorld& world();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Motion for a whole task plan (built by task_and_motion.hpp).
struct ManipulationPlan {
  std::vector<ActionMotion> actions;
  std::optional<MotionSegment> home;
  Scene final_scene;
};

}  // namespace srp::motion
