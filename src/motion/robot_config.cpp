// The robot's companion config (format at the top of robot_model.hpp): reads it, loads the URDF it
// names and checks that the named chain, links and values fit the URDF.
#include "core/error.hpp"
#include "core/json_reader.hpp"
#include "motion/robot_model.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace srp::motion {

namespace {

using nlohmann::json;

std::string read_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(SRP_E_IO, what + ": cannot open '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The joint that has `link` as its child, walking up; true when `ancestor_joint` is on the path.
bool joint_above_link(const RobotModel& m, int link, int ancestor_joint) {
  for (int cur = link; m.links[size_t(cur)].parent_joint >= 0;) {
    const int j = m.links[size_t(cur)].parent_joint;
    if (j == ancestor_joint) return true;
    cur = m.joints[size_t(j)].parent_link;
  }
  return false;
}

// The link a chain of fixed joints leads up to (a link welded to its parent counts as the parent).
int rigid_root(const RobotModel& m, int link) {
  while (m.links[size_t(link)].parent_joint >= 0 &&
         m.joints[size_t(m.links[size_t(link)].parent_joint)].type == JointType::Fixed)
    link = m.joints[size_t(m.links[size_t(link)].parent_joint)].parent_link;
  return link;
}

void disable_adjacent_pairs(RobotModel& m) {
  for (size_t a = 0; a < m.links.size(); ++a)
    for (size_t b = a + 1; b < m.links.size(); ++b) {
      const int ra = rigid_root(m, int(a)), rb = rigid_root(m, int(b));
      bool adjacent = ra == rb;
      for (int x : {ra, rb}) {
        const int other = x == ra ? rb : ra;
        const int j = m.links[size_t(x)].parent_joint;
        if (j >= 0 && rigid_root(m, m.joints[size_t(j)].parent_link) == other) adjacent = true;
      }
      if (adjacent) m.disabled_pairs.emplace_back(int(a), int(b));
    }
}

// The arm chain (named joints, movable, each below the previous one) and the end-effector link
// below its last joint.
void read_arm(const JsonReader& rd, const json& doc, const std::string& urdf_path, RobotModel& m) {
  const json& arm = doc["arm_joints"];
  rd.expect(arm, json::value_t::array, "an array of joint names", "arm_joints");
  if (arm.empty()) rd.error("arm_joints", "needs at least one joint");
  for (size_t i = 0; i < arm.size(); ++i) {
    const std::string path = "arm_joints[" + std::to_string(i) + "]";
    const std::string name = rd.string(arm[i], path);
    const int j = m.joint_index(name);
    if (j < 0) rd.error(path, "no joint '" + name + "' in " + urdf_path, SRP_E_NOT_FOUND);
    if (m.joints[size_t(j)].type == JointType::Fixed) rd.error(path, "joint '" + name + "' is fixed");
    if (std::find(m.arm.begin(), m.arm.end(), j) != m.arm.end()) rd.error(path, "joint '" + name + "' listed twice");
    if (!m.arm.empty() && !joint_above_link(m, m.joints[size_t(j)].child_link, m.arm.back()))
      rd.error(path, "broken chain: joint '" + name + "' does not lie below '" + m.joints[size_t(m.arm.back())].name + "'");
    m.arm.push_back(j);
  }
  const std::string ee = rd.string(doc["end_effector_link"], "end_effector_link");
  m.end_effector_link = m.link_index(ee);
  if (m.end_effector_link < 0) rd.error("end_effector_link", "no link '" + ee + "' in " + urdf_path, SRP_E_NOT_FOUND);
  if (!joint_above_link(m, m.end_effector_link, m.arm.back()))
    rd.error("end_effector_link", "broken chain: link '" + ee + "' does not lie below the last arm joint '" +
                                      m.joints[size_t(m.arm.back())].name + "'");
}

// The gripper's joints (none of them an arm joint) and its opening range.
void read_gripper(const JsonReader& rd, const json& g, const std::string& urdf_path, RobotModel& m) {
  rd.expect(g, json::value_t::object, "an object", "gripper");
  rd.only_keys(g, {"joints", "opening"}, "gripper");
  if (g.contains("joints")) {
    rd.expect(g["joints"], json::value_t::array, "an array of joint names", "gripper.joints");
    for (size_t i = 0; i < g["joints"].size(); ++i) {
      const std::string path = "gripper.joints[" + std::to_string(i) + "]";
      const std::string name = rd.string(g["joints"][i], path);
      const int j = m.joint_index(name);
      if (j < 0) rd.error(path, "no joint '" + name + "' in " + urdf_path, SRP_E_NOT_FOUND);
      if (std::find(m.arm.begin(), m.arm.end(), j) != m.arm.end()) rd.error(path, "'" + name + "' is an arm joint");
      m.gripper_joints.push_back(j);
    }
  }
  if (g.contains("opening")) {
    const Eigen::Vector2d o = rd.vec<2>(g["opening"], "gripper.opening");
    if (o[0] < 0 || o[1] < o[0]) rd.error("gripper.opening", "needs 0 <= min <= max");
    m.min_opening = o[0];
    m.max_opening = o[1];
  }
}

// Fixed values of joints outside the arm, each within its limits.
void read_joint_values(const JsonReader& rd, const json& v, const std::string& urdf_path, RobotModel& m) {
  rd.expect(v, json::value_t::object, "an object {joint name: value}", "joint_values");
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string path = "joint_values." + it.key();
    const int j = m.joint_index(it.key());
    if (j < 0) rd.error(path, "no joint '" + it.key() + "' in " + urdf_path, SRP_E_NOT_FOUND);
    const double value = rd.number(it.value(), path);
    const RobotJoint& joint = m.joints[size_t(j)];
    if (value < joint.lower || value > joint.upper)
      rd.error(path, format_number(value) + " outside the limits [" + format_number(joint.lower) + ", " + format_number(joint.upper) + "]");
    m.joint_values[size_t(j)] = value;
  }
}

// Home (default: the middle of the limits) and the acceleration limits (default 2), one value per
// arm joint.
void read_limits(const JsonReader& rd, const json& doc, RobotModel& m) {
  const int n = m.dof();
  auto read_vector = [&](const char* key) {
    const json& a = doc[key];
    rd.expect(a, json::value_t::array, "an array of numbers", key);
    if (int(a.size()) != n) rd.error(key, "expected " + std::to_string(n) + " numbers, one per arm joint (got " + std::to_string(a.size()) + ")");
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = rd.number(a[size_t(i)], std::string(key) + "[" + std::to_string(i) + "]");
    return v;
  };
  m.home = doc.contains("home") ? read_vector("home") : Eigen::VectorXd(0.5 * (m.lower() + m.upper()));
  for (int i = 0; i < n; ++i) {
    const RobotJoint& joint = m.joints[size_t(m.arm[size_t(i)])];
    if (m.home[i] < joint.lower || m.home[i] > joint.upper)
      rd.error("home[" + std::to_string(i) + "]", joint.name + ": " + format_number(m.home[i]) + " outside the limits [" +
                                                      format_number(joint.lower) + ", " + format_number(joint.upper) + "]");
  }
  m.acceleration_limits = doc.contains("acceleration_limits") ? read_vector("acceleration_limits") : Eigen::VectorXd::Constant(n, 2.0);
  for (int i = 0; i < n; ++i)
    if (m.acceleration_limits[i] <= 0) rd.error("acceleration_limits[" + std::to_string(i) + "]", "must be > 0");
}

// Link pairs whose collisions are ignored, besides the adjacent ones.
void read_disabled_collisions(const JsonReader& rd, const json& d, const std::string& urdf_path, RobotModel& m) {
  rd.expect(d, json::value_t::array, "an array of [link, link] pairs", "disabled_collisions");
  for (size_t i = 0; i < d.size(); ++i) {
    const std::string path = "disabled_collisions[" + std::to_string(i) + "]";
    rd.expect(d[i], json::value_t::array, "a [link, link] pair", path);
    if (d[i].size() != 2) rd.error(path, "expected two link names");
    int ab[2];
    for (size_t k = 0; k < 2; ++k) {
      const std::string name = rd.string(d[i][k], path + "[" + std::to_string(k) + "]");
      ab[k] = m.link_index(name);
      if (ab[k] < 0) rd.error(path + "[" + std::to_string(k) + "]", "no link '" + name + "' in " + urdf_path, SRP_E_NOT_FOUND);
    }
    m.disabled_pairs.emplace_back(std::min(ab[0], ab[1]), std::max(ab[0], ab[1]));
  }
}

}  // namespace

RobotModel load_robot(const std::string& config_path) {
  const JsonReader rd(config_path);
  json doc;
  try {
    doc = json::parse(read_file(config_path, "robot config"));
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    fail(SRP_E_FORMAT, config_path + ": malformed JSON: " + e.what());
  }
  rd.expect(doc, json::value_t::object, "an object", "(root)");
  rd.only_keys(doc, {"urdf", "arm_joints", "end_effector_link", "tcp", "gripper", "head_camera_link", "joint_values",
                     "home", "acceleration_limits", "disabled_collisions", "table_from_base"},
               "(root)");
  for (const char* key : {"urdf", "arm_joints", "end_effector_link"})
    if (!doc.contains(key)) rd.error("(root)", std::string("missing field '") + key + "'");

  const std::filesystem::path folder = std::filesystem::path(config_path).parent_path();
  std::string urdf_path = rd.string(doc["urdf"], "urdf");
  if (!std::filesystem::path(urdf_path).is_absolute()) urdf_path = (folder / urdf_path).string();
  RobotModel m = parse_urdf(read_file(urdf_path, config_path + ": urdf"), urdf_path,
                            std::filesystem::path(urdf_path).parent_path().string());
  m.source = config_path;

  read_arm(rd, doc, urdf_path, m);
  if (doc.contains("tcp")) m.ee_from_tcp = rd.pose(doc["tcp"], "tcp");

  if (doc.contains("gripper")) read_gripper(rd, doc["gripper"], urdf_path, m);
  if (doc.contains("head_camera_link")) {
    const std::string cam = rd.string(doc["head_camera_link"], "head_camera_link");
    m.camera_link = m.link_index(cam);
    if (m.camera_link < 0) rd.error("head_camera_link", "no link '" + cam + "' in " + urdf_path, SRP_E_NOT_FOUND);
  }
  if (doc.contains("joint_values")) read_joint_values(rd, doc["joint_values"], urdf_path, m);
  read_limits(rd, doc, m);
  disable_adjacent_pairs(m);
  if (doc.contains("disabled_collisions")) read_disabled_collisions(rd, doc["disabled_collisions"], urdf_path, m);
  std::sort(m.disabled_pairs.begin(), m.disabled_pairs.end());
  m.disabled_pairs.erase(std::unique(m.disabled_pairs.begin(), m.disabled_pairs.end()), m.disabled_pairs.end());
  if (doc.contains("table_from_base")) m.table_from_base = rd.pose(doc["table_from_base"], "table_from_base");
  return m;
}

}  // namespace srp::motion
