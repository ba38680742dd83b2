// Robot loading (src/motion/robot_model.cpp, robot_config.cpp: urdfdom + the companion JSON). The
// input is "CONFIG_JSON \0 URDF_TEXT": the URDF is written as fetch_like.urdf in the scratch folder
// and the config next to it (an empty config part means the bundled one, which names that file).
// A robot that loads is then asked for its link poses and TCP at home and its Jacobian.
#include "fuzz_common.hpp"
#include "motion/kinematics.hpp"
#include "motion/robot_model.hpp"

#include <cstring>
#include <sstream>

namespace {
std::string bundled_config;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  srp::fuzz::remove_scratch_at_exit();
  std::ifstream in(SRP_DATA_DIR "/robots/fetch_like.robot.json", std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  bundled_config = s.str();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 256 * 1024) return 0;
  const uint8_t* nul = static_cast<const uint8_t*>(std::memchr(data, 0, size));
  const size_t config_size = nul ? size_t(nul - data) : size;
  const std::string dir = srp::fuzz::scratch_dir();
  if (config_size == 0)
    srp::fuzz::write_bytes(dir + "/robot.json", reinterpret_cast<const uint8_t*>(bundled_config.data()),
                           bundled_config.size());
  else
    srp::fuzz::write_bytes(dir + "/robot.json", data, config_size);
  const size_t urdf_at = nul ? config_size + 1 : size;
  srp::fuzz::write_bytes(dir + "/fetch_like.urdf", data + urdf_at, size - urdf_at);
  srp::fuzz::expect_only_srp_errors("load_robot", [&] {
    const srp::motion::RobotModel robot = srp::motion::load_robot(dir + "/robot.json");
    std::vector<srp::Pose> poses;
    srp::motion::link_poses(robot, robot.home, 0.05, poses);
    (void)srp::motion::tcp_pose(robot, robot.home);
    (void)srp::motion::tcp_jacobian(robot, robot.home);
  });
  return 0;
}
