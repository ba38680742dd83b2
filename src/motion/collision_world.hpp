// The motion planner's collision world (FCL), in the table frame (z up, origin on the table top):
// the table as a slab under z = 0, every scene object as its mesh (a BVH shared per catalog object),
// the robot's links as their URDF collision shapes grown by a safety padding, and the held object
// attached to the TCP while carried. Checks: self-collision (except adjacent and disabled pairs),
// robot vs environment, held object vs environment and arm.
//
// Touch allowance: during approach, grasp, release and retreat the gripper (palm, fingers) and the
// held object may touch chosen objects or the table (MoveIt's "touch links"); everything else still
// counts. One world is used by one thread at a time (it keeps scratch buffers for its checks).
#pragma once

#include "model/catalog.hpp"
#include "motion/robot_model.hpp"

#include <memory>
#include <string>
#include <vector>

namespace srp::motion {

class CollisionWorld {
 public:
  static constexpr int kTable = -1;  // the table's index in touch lists and contact reports

  // `padding` (metres) grows every robot collision shape: a margin for tracking and perception error.
  explicit CollisionWorld(const RobotModel& robot, double padding = 0.005);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  const RobotModel& robot() const;
  void set_base_pose(const Pose& table_from_base);
  const Pose& base_pose() const;
  // A slab of the given extents whose top face is the plane z = 0, centred on `centre` (x, y).
  void set_table(double size_x, double size_y, double thickness = 0.04, const Eigen::Vector2d& centre = {0, 0});

  // Adds a scene object (its LOD `lod` mesh) and returns its index. The model must outlive the world.
  int add_object(const ObjectModel& model, const Pose& table_from_object, int lod = 1);
  int object_count() const;
  const ObjectModel& object_model(int index) const;
  const Pose& object_pose(int index) const;
  void set_object_pose(int index, const Pose& table_from_object);

  // While attached, object `index` moves with the TCP and is checked as part of the robot.
  void attach(int index, const Pose& tcp_from_object);
  void detach();  // the object stays where it was last carried to
  int attached() const;  // -1 when nothing is held
  // Pose of the held object for arm configuration q (table frame).
  Pose carried_pose(const Eigen::VectorXd& q) const;

  // Objects (indices, or kTable) that the gripper and the held object may touch; empty = none.
  void set_allowed_touch(std::vector<int> indices);

  struct Contact {
    std::string first, second;  // link or object names ("table", "held:<name>", "<link>")
  };
  // True when configuration q (arm joints) with the gripper at `opening` collides anywhere.
  // `contact` (optional) names the first colliding pair found.
  bool in_collision(const Eigen::VectorXd& q, double opening, Contact* contact = nullptr);
  // Same, for an object at a pose (no robot): true when it overlaps the table or another object
  // other than those in `ignore`.
  bool object_in_collision(const ObjectModel& model, const Pose& table_from_object, const std::vector<int>& ignore,
                           int lod = 1);
  // True when an object at a pose overlaps `other` (an object index or kTable) alone.
  bool object_hits(const ObjectModel& model, const Pose& table_from_object, int other, int lod = 1);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace srp::motion
