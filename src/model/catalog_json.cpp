// The catalog JSON reader (format documented at the top of catalog.hpp). Every field is checked
// with its JSON path so that a bad file says exactly where it is wrong; all metadata is parsed
// before any mesh is loaded so cheap mistakes are reported first.
#include "core/error.hpp"
#include "core/json_reader.hpp"
#include "model/catalog.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

namespace srp {

namespace {

using nlohmann::json;
using Reader = srp::JsonReader;

void parse_symmetry(const Reader& rd, const json& j, double unit_scale, const std::string& path, ObjectModel& o) {
  const char* expected = "expected \"none\", {\"continuous_axis\": [x, y, z]} or {\"discrete\": [[16 numbers], ...]}";
  if (j.is_string()) {
    if (j.get<std::string>() != "none") rd.error(path, "unknown symmetry '" + j.get<std::string>() + "' (" + expected + ")");
    o.symmetry = Symmetry::None;
    return;
  }
  if (!j.is_object()) rd.error(path, std::string(expected) + " (got " + j.type_name() + ")");
  rd.only_keys(j, {"continuous_axis", "discrete"}, path);
  const bool cont = j.contains("continuous_axis"), disc = j.contains("discrete");
  if (cont == disc) rd.error(path, std::string("needs exactly one of 'continuous_axis' and 'discrete'"));
  if (cont) {
    const Eigen::Vector3d axis = rd.vec<3>(j["continuous_axis"], path + ".continuous_axis");
    if (axis.norm() < 1e-9) rd.error(path + ".continuous_axis", "axis has zero length");
    o.symmetry = Symmetry::Continuous;
    o.symmetry_axis = axis.normalized();
    return;
  }
  const json& list = j["discrete"];
  rd.expect(list, json::value_t::array, "an array of 4x4 matrices", path + ".discrete");
  o.symmetries.clear();
  for (size_t k = 0; k < list.size(); ++k) {
    const std::string where = path + ".discrete[" + std::to_string(k) + "]";
    const Eigen::Matrix<double, 16, 1> m = rd.vec<16>(list[k], where);
    const Pose s = symmetry_from_rowmajor(m.data(), unit_scale, rd.file() + ": " + where);
    if (!is_identity_pose(s)) o.symmetries.push_back(s);
  }
  o.symmetry = o.symmetries.empty() ? Symmetry::None : Symmetry::Discrete;
}

ProximityRegion parse_proximity(const Reader& rd, const json& j, const std::string& path) {
  rd.expect(j, json::value_t::object, "an object", path);
  rd.only_keys(j, {"shape", "size", "pose"}, path);
  ProximityRegion region;
  if (!j.contains("shape")) rd.error(path, "missing field 'shape'");
  const std::string shape = rd.string(j["shape"], path + ".shape");
  if (shape == "cylinder") region.shape = ProximityRegion::Shape::Cylinder;
  else if (shape == "box") region.shape = ProximityRegion::Shape::Box;
  else rd.error(path + ".shape", "unknown shape '" + shape + "' (expected \"cylinder\" or \"box\")");
  if (!j.contains("size")) rd.error(path, "missing field 'size'");
  region.size = rd.vec<3>(j["size"], path + ".size");
  for (int i = 0; i < 3; ++i)
    if (region.size[i] <= 0) rd.error(path + ".size[" + std::to_string(i) + "]", "must be > 0 (got " + format_number(region.size[i]) + ")");
  if (j.contains("pose")) region.object_from_region = rd.pose(j["pose"], path + ".pose");
  return region;
}

// Parses one entry's metadata (no mesh yet); returns the mesh path as written.
std::string parse_object(const Reader& rd, const json& j, const std::string& path, ObjectModel& o) {
  rd.expect(j, json::value_t::object, "an object", path);
  rd.only_keys(j, {"id", "name", "mesh", "unit_scale", "symmetry", "support", "grasps", "proximity"}, path);
  if (!j.contains("id")) rd.error(path, "missing field 'id'");
  const json& id = j["id"];
  if (!id.is_number_integer()) rd.error(path + ".id", std::string("expected an integer (got ") + (id.is_number() ? "a fraction" : id.type_name()) + ")");
  const int64_t id_value = id.get<int64_t>();
  if (id_value < 1 || id_value > INT32_MAX) rd.error(path + ".id", "must be in 1..2147483647 (got " + std::to_string(id_value) + ")");
  o.id = int(id_value);

  if (j.contains("name")) {
    o.name = rd.string(j["name"], path + ".name");
    if (o.name.empty()) rd.error(path + ".name", "must not be empty");
  } else {
    char buf[32];
    std::snprintf(buf, sizeof buf, "obj_%06d", o.id);
    o.name = buf;
  }

  if (j.contains("unit_scale")) {
    o.unit_scale = rd.number(j["unit_scale"], path + ".unit_scale");
    if (o.unit_scale <= 0) rd.error(path + ".unit_scale", "must be > 0 (got " + format_number(o.unit_scale) + ")");
  }
  if (j.contains("symmetry")) parse_symmetry(rd, j["symmetry"], o.unit_scale, path + ".symmetry", o);
  if (j.contains("support")) {
    const std::string s = rd.string(j["support"], path + ".support");
    if (s == "none") o.support = Support::None;
    else if (s == "on") o.support = Support::On;
    else if (s == "in") o.support = Support::In;
    else rd.error(path + ".support", "unknown support '" + s + "' (expected \"none\", \"on\" or \"in\")");
  }
  if (j.contains("grasps")) {
    const json& g = j["grasps"];
    rd.expect(g, json::value_t::array, "an array of poses", path + ".grasps");
    for (size_t k = 0; k < g.size(); ++k) o.grasps.push_back(rd.pose(g[k], path + ".grasps[" + std::to_string(k) + "]"));
  }
  if (j.contains("proximity")) o.proximity = parse_proximity(rd, j["proximity"], path + ".proximity");

  if (!j.contains("mesh")) rd.error(path, "missing field 'mesh'");
  const std::string mesh = rd.string(j["mesh"], path + ".mesh");
  if (mesh.empty()) rd.error(path + ".mesh", "must not be empty");
  return mesh;
}

}  // namespace

Catalog load_catalog_json(const std::string& json_path, const CatalogOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(json_path, ec)) fail(SRP_E_NOT_FOUND, json_path + ": no such catalog file");
  const json root = read_json_file(json_path);

  const Reader rd(json_path);
  if (!root.is_object()) rd.error("(root)", std::string("expected an object (got ") + root.type_name() + ")");
  rd.only_keys(root, {"objects"}, "(root)");
  if (!root.contains("objects")) rd.error("(root)", "missing field 'objects'");
  const json& list = root["objects"];
  rd.expect(list, json::value_t::array, "an array", "objects");

  Catalog catalog;
  std::vector<std::string> mesh_files;
  std::map<int, size_t> seen;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = "objects[" + std::to_string(i) + "]";
    ObjectModel o;
    mesh_files.push_back(parse_object(rd, list[i], path, o));
    const auto [it, inserted] = seen.emplace(o.id, i);
    if (!inserted)
      rd.error(path + ".id", "duplicate id " + std::to_string(o.id) + " (also objects[" + std::to_string(it->second) + "])");
    catalog.objects.push_back(std::move(o));
  }

  const fs::path base = fs::path(json_path).parent_path();
  for (size_t i = 0; i < catalog.objects.size(); ++i) {
    ObjectModel& o = catalog.objects[i];
    const std::string path = "objects[" + std::to_string(i) + "].mesh";
    const fs::path mesh = fs::path(mesh_files[i]);
    o.mesh_path = (mesh.is_absolute() ? mesh : (base / mesh)).lexically_normal().string();
    if (!fs::exists(o.mesh_path, ec)) rd.error(path, "no such mesh file '" + o.mesh_path + "'", SRP_E_NOT_FOUND);
    try {
      o.mesh = load_mesh(o.mesh_path, o.unit_scale);
      finish_object(o, options);
    } catch (const Error& e) {
      rd.error(path, e.what(), e.code());
    }
  }
  return catalog;
}

}  // namespace srp
