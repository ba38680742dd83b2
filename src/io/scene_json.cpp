// The scene JSON file (format in scene_json.hpp). Error messages name the file and the JSON path of
// the offending value ("scene.json: objects[1].pose.q: expected 4 numbers, found 3").
#include "io/scene_json.hpp"

#include "core/error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace srp {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(SRP_E_NOT_FOUND, "scene file '" + path + "' does not exist");
  if (fs::is_directory(path, ec)) fail(SRP_E_IO, "scene file '" + path + "' is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(SRP_E_IO, "scene file '" + path + "' could not be opened for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) fail(SRP_E_IO, "scene file '" + path + "' could not be read");
  return ss.str();
}

// "file: a.b" for the first level, "file: a.b.c" below.
std::string join(const std::string& what, const std::string& field) {
  if (what.empty()) return field;
  return what.find(": ") == std::string::npos ? what + ": " + field : what + "." + field;
}

const json* find(const json& obj, const char* field) {
  const auto it = obj.find(field);
  return it == obj.end() ? nullptr : &*it;
}

const json& require(const json& obj, const char* field, const std::string& what) {
  const json* v = find(obj, field);
  if (!v) fail(SRP_E_FORMAT, what + ": missing field \"" + field + "\"");
  return *v;
}

double number(const json& v, const std::string& what) {
  if (!v.is_number()) fail(SRP_E_FORMAT, what + ": expected a number, found " + v.type_name());
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(SRP_E_FORMAT, what + ": value is not finite");
  return d;
}

int integer(const json& v, const std::string& what) {
  if (v.is_number_integer()) {
    if (v.is_number_unsigned() ? v.get<uint64_t>() > uint64_t(INT32_MAX)
                               : (v.get<int64_t>() < INT32_MIN || v.get<int64_t>() > INT32_MAX))
      fail(SRP_E_FORMAT, what + ": integer out of range");
    return int(v.get<int64_t>());
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (std::isfinite(d) && d == std::floor(d) && d >= INT32_MIN && d <= INT32_MAX) return int(d);
    fail(SRP_E_FORMAT, what + ": expected an integer, found " + v.dump());
  }
  fail(SRP_E_FORMAT, what + ": expected an integer, found " + v.type_name());
}

template <size_t N>
std::array<double, N> numbers(const json& v, const std::string& what) {
  if (!v.is_array() || v.size() != N)
    fail(SRP_E_FORMAT, what + ": expected " + std::to_string(N) + " numbers, found " +
                           (v.is_array() ? std::to_string(v.size()) : std::string("a ") + v.type_name()));
  std::array<double, N> out{};
  for (size_t i = 0; i < N; ++i) out[i] = number(v[i], what + "[" + std::to_string(i) + "]");
  return out;
}

void require_finite(double v, const std::string& what) {
  if (!std::isfinite(v)) fail(SRP_E_INVALID_ARG, what + " is not finite");
}

Camera camera_from_json(const json& j, const std::string& what) {
  if (!j.is_object()) fail(SRP_E_FORMAT, what + ": expected an object, found " + j.type_name());
  Camera c;
  c.fx = number(require(j, "fx", what), what + ".fx");
  c.fy = number(require(j, "fy", what), what + ".fy");
  c.cx = number(require(j, "cx", what), what + ".cx");
  c.cy = number(require(j, "cy", what), what + ".cy");
  if (!(c.fx > 0)) fail(SRP_E_FORMAT, what + ".fx: must be > 0");
  if (!(c.fy > 0)) fail(SRP_E_FORMAT, what + ".fy: must be > 0");
  // width/height are optional (0 = unknown) so that scenes without a fixed image size still load.
  if (const json* w = find(j, "width")) c.width = integer(*w, what + ".width");
  if (const json* h = find(j, "height")) c.height = integer(*h, what + ".height");
  if (c.width < 0) fail(SRP_E_FORMAT, what + ".width: must be >= 0");
  if (c.height < 0) fail(SRP_E_FORMAT, what + ".height: must be >= 0");
  return c;
}

json camera_to_json(const Camera& c) {
  require_finite(c.fx, "scene camera.fx");
  require_finite(c.fy, "scene camera.fy");
  require_finite(c.cx, "scene camera.cx");
  require_finite(c.cy, "scene camera.cy");
  return json{{"fx", c.fx}, {"fy", c.fy}, {"cx", c.cx}, {"cy", c.cy}, {"width", c.width}, {"height", c.height}};
}

}  // namespace

nlohmann::json pose_to_json(const Pose& pose) {
  if (!pose.matrix().allFinite()) fail(SRP_E_INVALID_ARG, "pose is not finite");
  // The quaternion in the canonical hemisphere (w >= 0) so that output is deterministic.
  Eigen::Quaterniond q(pose.rotation());
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d p = pose.translation();
  return json{{"p", {p.x(), p.y(), p.z()}}, {"q", {q.w(), q.x(), q.y(), q.z()}}};
}

Pose pose_from_json(const nlohmann::json& j, const std::string& what) {
  if (!j.is_object()) fail(SRP_E_FORMAT, what + ": expected an object {\"p\": [x,y,z], \"q\": [w,x,y,z]}, found " +
                                             j.type_name());
  const auto p = numbers<3>(require(j, "p", what), what + ".p");
  const auto qv = numbers<4>(require(j, "q", what), what + ".q");
  Eigen::Quaterniond q(qv[0], qv[1], qv[2], qv[3]);
  const double n = q.norm();
  if (!(n > 1e-6)) fail(SRP_E_FORMAT, what + ".q: quaternion norm " + std::to_string(n) + " is below 1e-6");
  q.coeffs() /= n;
  Pose pose = Pose::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return pose;
}

Scene scene_from_json(const nlohmann::json& j, const std::string& what) {
  if (!j.is_object()) fail(SRP_E_FORMAT, what + ": expected a JSON object, found " + j.type_name());
  Scene scene;
  scene.camera = camera_from_json(require(j, "camera", what), join(what, "camera"));
  if (const json* t = find(j, "camera_from_table"))
    scene.camera_from_table = pose_from_json(*t, join(what, "camera_from_table"));

  bool table_frame = false;
  if (const json* f = find(j, "frame")) {
    if (!f->is_string()) fail(SRP_E_FORMAT, join(what, "frame") + ": expected \"camera\" or \"table\", found " + f->type_name());
    const std::string frame = f->get<std::string>();
    if (frame == "table")
      table_frame = true;
    else if (frame != "camera")
      fail(SRP_E_FORMAT, join(what, "frame") + ": expected \"camera\" or \"table\", found \"" + frame + "\"");
    if (table_frame && !scene.camera_from_table)
      fail(SRP_E_FORMAT, join(what, "frame") + ": \"table\" needs camera_from_table");
  }

  if (const json* objs = find(j, "objects")) {
    const std::string base = join(what, "objects");
    if (!objs->is_array()) fail(SRP_E_FORMAT, base + ": expected an array, found " + objs->type_name());
    scene.objects.reserve(objs->size());
    for (size_t i = 0; i < objs->size(); ++i) {
      const std::string ow = base + "[" + std::to_string(i) + "]";
      const json& o = (*objs)[i];
      if (!o.is_object()) fail(SRP_E_FORMAT, ow + ": expected an object, found " + o.type_name());
      SceneObject so;
      so.object_id = integer(require(o, "id", ow), ow + ".id");
      const Pose pose = pose_from_json(require(o, "pose", ow), ow + ".pose");
      so.camera_from_object = table_frame ? Pose(*scene.camera_from_table * pose) : pose;
      if (const json* s = find(o, "score")) so.score = number(*s, ow + ".score");
      scene.objects.push_back(so);
    }
  }
  return scene;
}

nlohmann::json scene_to_json(const Scene& scene) {
  json j;
  j["camera"] = camera_to_json(scene.camera);
  if (scene.camera_from_table) j["camera_from_table"] = pose_to_json(*scene.camera_from_table);
  j["frame"] = "camera";
  json objs = json::array();
  for (const SceneObject& o : scene.objects) {
    require_finite(o.score, "scene object " + std::to_string(o.object_id) + " score");
    objs.push_back(json{{"id", o.object_id}, {"pose", pose_to_json(o.camera_from_object)}, {"score", o.score}});
  }
  j["objects"] = std::move(objs);
  return j;
}

SceneFile read_scene_json(const std::string& path) {
  const std::string text = read_text(path);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    fail(SRP_E_FORMAT, path + ": malformed JSON: " + e.what());
  }
  SceneFile out;
  out.scene = scene_from_json(j, path);
  if (const json* c = find(j, "catalog")) {
    if (!c->is_string()) fail(SRP_E_FORMAT, path + ": catalog: expected a path string, found " + c->type_name());
    const fs::path cat = c->get<std::string>();
    if (cat.empty()) fail(SRP_E_FORMAT, path + ": catalog: empty path");
    out.catalog_path = (cat.is_absolute() ? cat : (fs::path(path).parent_path() / cat)).lexically_normal().string();
  }
  return out;
}

void write_scene_json(const Scene& scene, const std::string& path, const std::string& catalog_path) {
  json j = scene_to_json(scene);
  if (!catalog_path.empty()) {
    // Stored relative to the scene file when the caller gives an absolute path (so the pair can be
    // moved together); a relative path is taken as already relative to the scene file.
    fs::path cat = catalog_path;
    if (cat.is_absolute()) {
      std::error_code ec;
      const fs::path dir = fs::absolute(fs::path(path), ec).parent_path().lexically_normal();
      const fs::path rel = cat.lexically_normal().lexically_relative(dir);
      if (!ec && !rel.empty()) cat = rel;
    }
    j["catalog"] = cat.generic_string();
  }
  const std::string text = j.dump(2) + "\n";
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) fail(SRP_E_IO, "scene file '" + path + "' could not be opened for writing");
  out.write(text.data(), std::streamsize(text.size()));
  out.close();
  if (!out) fail(SRP_E_IO, "scene file '" + path + "' could not be written");
}

}  // namespace srp
