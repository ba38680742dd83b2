// URDF -> RobotModel (urdfdom parses the XML and builds the tree; this file flattens it into
// topologically ordered links and joints with Eigen poses) and the model's small queries.
#include "motion/robot_model.hpp"

#include "core/error.hpp"
#include "core/log.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>

namespace srp::motion {

namespace {

constexpr double kPi = 3.14159265358979323846;

// urdfdom reports through console_bridge, which prints to the console by default. While we parse,
// its messages are collected (for our error message) and forwarded to the log instead; the host's
// own handler is restored afterwards. console_bridge's handler is process-wide, hence the mutex.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
    srp::log(level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR ? SRP_LOG_WARN : SRP_LOG_DEBUG, "urdfdom: " + text);
  }
  std::string messages;
};

std::mutex& console_mutex() {
  static std::mutex m;
  return m;
}

Pose to_pose(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Pose out = Pose::Identity();
  out.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return out;
}

CollisionShape to_shape(const urdf::Collision& c, const std::string& where, const std::string& base_directory) {
  CollisionShape s;
  s.link_from_shape = to_pose(c.origin);
  if (!c.geometry) fail(SRP_E_FORMAT, where + ": collision without geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      s.type = CollisionShape::Type::Box;
      s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& y = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.type = CollisionShape::Type::Cylinder;
      s.size = Eigen::Vector3d(y.radius, y.radius, y.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& y = static_cast<const urdf::Sphere&>(*c.geometry);
      s.type = CollisionShape::Type::Sphere;
      s.size = Eigen::Vector3d(y.radius, y.radius, y.radius);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
      s.type = CollisionShape::Type::Mesh;
      s.size = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      std::string file = m.filename;
      if (file.rfind("file://", 0) == 0) file = file.substr(7);
      if (file.rfind("package://", 0) == 0)
        fail(SRP_E_FORMAT, where + ": mesh '" + m.filename + "' uses package:// (no ROS package paths here; use a path relative to the URDF)");
      s.mesh_path = std::filesystem::path(file).is_absolute() ? file : (std::filesystem::path(base_directory) / file).string();
      break;
    }
  }
  if (!s.size.allFinite() || (s.size.array() <= 0).any())
    fail(SRP_E_FORMAT, where + ": collision geometry sizes must be finite and > 0");
  return s;
}

}  // namespace

RobotModel parse_urdf(const std::string& urdf_text, const std::string& where, const std::string& base_directory) {
  urdf::ModelInterfaceSharedPtr urdf;
  std::string messages;
  {
    std::lock_guard<std::mutex> lock(console_mutex());
    CapturingHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      urdf = urdf::parseURDF(urdf_text);
    } catch (...) {
      console_bridge::restorePreviousOutputHandler();
      throw;
    }
    console_bridge::restorePreviousOutputHandler();
    messages = handler.messages;
  }
  if (!urdf || !urdf->getRoot())
    fail(SRP_E_FORMAT, where + ": not a valid URDF" + (messages.empty() ? std::string() : " (" + messages + ")"));

  RobotModel model;
  model.name = urdf->getName();
  model.source = where;
  // Breadth-first from the root: links get indices in visiting order, joints after their parent.
  std::vector<urdf::LinkConstSharedPtr> queue{urdf->getRoot()};
  std::map<std::string, int> link_index;
  for (size_t head = 0; head < queue.size(); ++head) {
    const urdf::Link& ul = *queue[head];
    RobotLink link;
    link.name = ul.name;
    for (size_t k = 0; k < ul.collision_array.size(); ++k)
      if (ul.collision_array[k])
        link.shapes.push_back(to_shape(*ul.collision_array[k], where + ": link '" + ul.name + "' collision " + std::to_string(k), base_directory));
    const int index = int(model.links.size());
    link_index[ul.name] = index;
    if (ul.parent_joint) {
      const urdf::Joint& uj = *ul.parent_joint;
      const std::string jwhere = where + ": joint '" + uj.name + "'";
      RobotJoint joint;
      joint.name = uj.name;
      joint.parent_link = link_index.at(uj.parent_link_name);
      joint.child_link = index;
      joint.parent_from_origin = to_pose(uj.parent_to_joint_origin_transform);
      joint.axis = Eigen::Vector3d(uj.axis.x, uj.axis.y, uj.axis.z);
      switch (uj.type) {
        case urdf::Joint::FIXED: joint.type = JointType::Fixed; break;
        case urdf::Joint::REVOLUTE: joint.type = JointType::Revolute; break;
        case urdf::Joint::CONTINUOUS: joint.type = JointType::Continuous; break;
        case urdf::Joint::PRISMATIC: joint.type = JointType::Prismatic; break;
        default: fail(SRP_E_FORMAT, jwhere + ": type must be fixed, revolute, continuous or prismatic (floating and planar joints are not supported)");
      }
      if (joint.type != JointType::Fixed) {
        if (!joint.axis.allFinite() || joint.axis.norm() < 1e-9) fail(SRP_E_FORMAT, jwhere + ": axis has zero length");
        joint.axis.normalize();
        if (joint.type == JointType::Continuous) {
          joint.lower = -kPi;
          joint.upper = kPi;
        } else {
          if (!uj.limits) fail(SRP_E_FORMAT, jwhere + ": missing <limit>");
          joint.lower = uj.limits->lower;
          joint.upper = uj.limits->upper;
          if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper) || joint.lower > joint.upper)
            fail(SRP_E_FORMAT, jwhere + ": joint limits inverted or not finite (lower " + std::to_string(joint.lower) +
                                   " > upper " + std::to_string(joint.upper) + ")");
        }
        if (uj.limits && uj.limits->velocity > 0 && std::isfinite(uj.limits->velocity)) joint.max_velocity = uj.limits->velocity;
      }
      link.parent_joint = int(model.joints.size());
      model.joints.push_back(joint);
    }
    model.links.push_back(std::move(link));
    for (const auto& child : ul.child_links) queue.push_back(child);
  }
  model.joint_values.assign(model.joints.size(), 0.0);
  for (size_t j = 0; j < model.joints.size(); ++j)
    model.joint_values[j] = std::clamp(0.0, model.joints[j].lower, model.joints[j].upper);
  return model;
}

Eigen::VectorXd RobotModel::lower() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints[size_t(arm[size_t(i)])].lower;
  return v;
}

Eigen::VectorXd RobotModel::upper() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints[size_t(arm[size_t(i)])].upper;
  return v;
}

Eigen::VectorXd RobotModel::velocity_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints[size_t(arm[size_t(i)])].max_velocity;
  return v;
}

int RobotModel::link_index(const std::string& link_name) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link_name) return int(i);
  return -1;
}

int RobotModel::joint_index(const std::string& joint_name) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == joint_name) return int(i);
  return -1;
}

bool RobotModel::pair_disabled(int a, int b) const {
  const std::pair<int, int> key(std::min(a, b), std::max(a, b));
  return std::binary_search(disabled_pairs.begin(), disabled_pairs.end(), key);
}

std::vector<int> RobotModel::gripper_links() const {
  std::vector<int> out;
  for (size_t l = 0; l < links.size(); ++l) {
    // Walk up through fixed and gripper joints; the link belongs to the gripper if that reaches
    // the end-effector link.
    int cur = int(l);
    while (cur != end_effector_link && links[size_t(cur)].parent_joint >= 0) {
      const int j = links[size_t(cur)].parent_joint;
      const bool passive = joints[size_t(j)].type == JointType::Fixed ||
                           std::find(gripper_joints.begin(), gripper_joints.end(), j) != gripper_joints.end();
      if (!passive) break;
      cur = joints[size_t(j)].parent_link;
    }
    if (cur == end_effector_link) out.push_back(int(l));
  }
  return out;
}

void RobotModel::check_configuration(const Eigen::VectorXd& q, const std::string& what) const {
  if (q.size() != dof())
    fail(SRP_E_INVALID_ARG, what + ": expected " + std::to_string(dof()) + " joint values (got " + std::to_string(q.size()) + ")");
  for (int i = 0; i < dof(); ++i) {
    const RobotJoint& j = joints[size_t(arm[size_t(i)])];
    if (!std::isfinite(q[i])) fail(SRP_E_INVALID_ARG, what + "[" + std::to_string(i) + "] (" + j.name + "): not finite");
    if (q[i] < j.lower - 1e-9 || q[i] > j.upper + 1e-9)
      fail(SRP_E_INVALID_ARG, what + "[" + std::to_string(i) + "] (" + j.name + "): " + std::to_string(q[i]) +
                                  " outside the limits [" + std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
  }
}

}  // namespace srp::motion
