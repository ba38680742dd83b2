// Checked access to JSON documents read from users' files: every error names `file: json.path` and
// what was expected, e.g. "robot.json: arm_joints[2]: expected a string (got number)". Shared by the
// catalog, robot config and other readers of outside JSON.
#pragma once

#include "core/error.hpp"
#include "core/pose.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

namespace srp {

// The JSON document in a file. SRP_E_NOT_FOUND (cannot open), SRP_E_IO (read failed),
// SRP_E_FORMAT ("PATH: malformed JSON at byte N: ..."; numbers out of a double's range too).
nlohmann::json read_json_file(const std::string& path);

// %g formatting for messages.
inline std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

class JsonReader {
 public:
  using json = nlohmann::json;
  explicit JsonReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void error(const std::string& path, const std::string& message,
                          srp_status code = SRP_E_FORMAT) const {
    fail(code, file_ + ": " + path + ": " + message);
  }

  void expect(const json& j, json::value_t type, const char* type_name, const std::string& path) const {
    const bool ok = type == json::value_t::number_float ? j.is_number() : j.type() == type;
    if (!ok) error(path, std::string("expected ") + type_name + " (got " + j.type_name() + ")");
  }

  void only_keys(const json& j, std::initializer_list<const char*> allowed, const std::string& path) const {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() == "comment") continue;
      bool known = false;
      for (const char* a : allowed) known |= it.key() == a;
      if (!known) error(path, "unknown field '" + it.key() + "'");
    }
  }

  double number(const json& j, const std::string& path) const {
    expect(j, json::value_t::number_float, "a number", path);
    const double v = j.get<double>();
    if (!std::isfinite(v)) error(path, "must be finite");
    return v;
  }

  std::string string(const json& j, const std::string& path) const {
    expect(j, json::value_t::string, "a string", path);
    return j.get<std::string>();
  }

  template <int N>
  Eigen::Matrix<double, N, 1> vec(const json& j, const std::string& path) const {
    expect(j, json::value_t::array, "an array", path);
    if (j.size() != size_t(N)) error(path, "expected " + std::to_string(N) + " numbers (got " + std::to_string(j.size()) + ")");
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = number(j[size_t(i)], path + "[" + std::to_string(i) + "]");
    return v;
  }

  Pose pose(const json& j, const std::string& path) const {
    expect(j, json::value_t::object, "an object {\"p\": [x, y, z], \"q\": [w, x, y, z]}", path);
    only_keys(j, {"p", "q"}, path);
    if (!j.contains("p")) error(path, "missing field 'p'");
    if (!j.contains("q")) error(path, "missing field 'q'");
    const Eigen::Vector3d p = vec<3>(j["p"], path + ".p");
    const Eigen::Vector4d q = vec<4>(j["q"], path + ".q");
    const double n = q.norm();
    if (n <= 1e-6) error(path + ".q", "quaternion norm " + format_number(n) + " is too small (<= 1e-6)");
    Pose pose = Pose::Identity();
    pose.linear() = Eigen::Quaterniond(q[0] / n, q[1] / n, q[2] / n, q[3] / n).toRotationMatrix();
    pose.translation() = p;
    return pose;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace srp
