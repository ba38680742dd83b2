// A robot arm as the motion planner sees it: the URDF's kinematic tree (links with primitive or mesh
// collision shapes, joints with origins, axes and limits) plus a companion config naming the arm's
// joint chain, the end-effector link and tool centre point, the gripper, the head camera and where
// the robot stands at the table. Immutable once loaded; shared by planners on many threads.
//
// ---- Companion config (JSON) --------------------------------------------------------------------
//   {
//     "urdf": "fetch_like.urdf",              // relative to the config's folder, or absolute
//     "arm_joints": ["shoulder_pan_joint", ...],  // the planned chain, base to tip; revolute,
//                                             // continuous or prismatic joints on one path of the tree
//     "end_effector_link": "gripper_link",    // must lie below the last arm joint
//     "tcp": {"p": [..], "q": [w, x, y, z]},  // end_effector_link_from_tcp; the TCP frame follows the
//                                             // catalog's grasp convention: z = approach, x = across
//                                             // the fingers, origin between the finger pads
//     "gripper": {"joints": [..], "opening": [min, max]},  // metres between the pads; each gripper
//                                             // joint moves opening / number of gripper joints
//     "head_camera_link": "...",              // optional: the optical frame (z forward, x right, y down)
//     "joint_values": {"torso_lift_joint": 0.35},  // optional: values of joints not in the arm (else 0)
//     "home": [..],                           // optional: arm configuration (else the limits' middle)
//     "acceleration_limits": [..],            // optional: rad/s^2 or m/s^2 per arm joint (else 2.0)
//     "disabled_collisions": [["a", "b"]],    // optional: link pairs never checked against each other
//     "table_from_base": {"p": .., "q": ..}   // optional: where the robot's root link stands in the
//   }                                         // table frame (z up, origin on the table top)
// Continuous joints are planned within [-pi, pi]. Link pairs joined by one joint (parent and child,
// also through chains of fixed joints) are never checked against each other.
#pragma once

#include "core/pose.hpp"

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace srp::motion {

struct CollisionShape {
  enum class Type { Box, Cylinder, Sphere, Mesh } type = Type::Box;
  Eigen::Vector3d size{0, 0, 0};  // Box: full extents; Cylinder: radius, length (along z); Sphere: radius
  std::string mesh_path;          // Mesh: resolved path, scaled by `size` per axis
  Pose link_from_shape = Pose::Identity();
};

struct RobotLink {
  std::string name;
  int parent_joint = -1;  // -1 for the root
  std::vector<CollisionShape> shapes;
};

enum class JointType { Fixed, Revolute, Continuous, Prismatic };

struct RobotJoint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1, child_link = -1;
  Pose parent_from_origin = Pose::Identity();
  Eigen::Vector3d axis{0, 0, 1};  // unit, in the joint's origin frame
  double lower = 0, upper = 0;    // radians or metres
  double max_velocity = 1.0;      // rad/s or m/s
};

class RobotModel {
 public:
  std::string name;
  std::string source;              // the config (or URDF) path, for messages
  std::vector<RobotLink> links;    // [0] = the root
  std::vector<RobotJoint> joints;  // topological order: a joint's parent link is placed before it
  std::vector<int> arm;            // joint indices of the planned chain, base to tip
  int end_effector_link = -1;
  Pose ee_from_tcp = Pose::Identity();
  std::vector<int> gripper_joints;
  double min_opening = 0, max_opening = 0;
  int camera_link = -1;
  std::vector<double> joint_values;  // per joint: the value used when the joint is not planned
  Eigen::VectorXd home, acceleration_limits;
  std::vector<std::pair<int, int>> disabled_pairs;  // link index pairs (first < second), sorted
  Pose table_from_base = Pose::Identity();

  int dof() const { return int(arm.size()); }
  Eigen::VectorXd lower() const;
  Eigen::VectorXd upper() const;
  Eigen::VectorXd velocity_limits() const;
  int link_index(const std::string& link_name) const;   // -1 when absent
  int joint_index(const std::string& joint_name) const;  // -1 when absent
  bool pair_disabled(int a, int b) const;
  // Links rigidly attached to the end effector or moved only by the gripper joints (palm, fingers).
  std::vector<int> gripper_links() const;
  // Throws SRP_E_INVALID_ARG naming `what` when q has the wrong size, a non-finite entry or an
  // entry outside the joint limits (by more than 1e-9).
  void check_configuration(const Eigen::VectorXd& q, const std::string& what) const;
};

// Loads the companion config and the URDF it names. Throws srp::Error: SRP_E_IO (unreadable file),
// SRP_E_FORMAT (malformed JSON or URDF, unknown keys, a broken chain, a missing end-effector link,
// inverted joint limits, a home outside the limits), each naming the file and field.
RobotModel load_robot(const std::string& config_path);

// The URDF half, exposed for tests: parses URDF text into links and joints (no config applied).
// `where` names the source in messages. Mesh paths are resolved against `base_directory`.
RobotModel parse_urdf(const std::string& urdf_text, const std::string& where, const std::string& base_directory);

}  // namespace srp::motion
