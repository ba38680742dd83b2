// The BOP models folder reader: models_info.json + obj_XXXXXX.ply in millimetres (format notes
// at the top of catalog.hpp).
#include "core/error.hpp"
#include "model/catalog.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace srp {

namespace {

using nlohmann::json;

constexpr double kMillimetre = 0.001;

// A key of models_info.json as an object id, or -1.
int parse_id(const std::string& key) {
  if (key.empty() || key.size() > 9 || !std::all_of(key.begin(), key.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  const int id = std::stoi(key);
  return id >= 1 ? id : -1;
}

std::vector<double> numbers(const json& j, size_t count, const std::string& where) {
  if (!j.is_array() || j.size() != count)
    fail(SRP_E_FORMAT, where + ": expected an array of " + std::to_string(count) + " numbers");
  std::vector<double> out(count);
  for (size_t i = 0; i < count; ++i) {
    if (!j[i].is_number()) fail(SRP_E_FORMAT, where + "[" + std::to_string(i) + "]: expected a number");
    out[i] = j[i].get<double>();
    if (!std::isfinite(out[i])) fail(SRP_E_FORMAT, where + "[" + std::to_string(i) + "]: must be finite");
  }
  return out;
}

void parse_symmetries(const json& info, const std::string& where, ObjectModel& o) {
  if (info.contains("symmetries_discrete")) {
    const json& list = info["symmetries_discrete"];
    if (!list.is_array()) fail(SRP_E_FORMAT, where + ".symmetries_discrete: expected an array");
    for (size_t k = 0; k < list.size(); ++k) {
      const std::string w = where + ".symmetries_discrete[" + std::to_string(k) + "]";
      const std::vector<double> m = numbers(list[k], 16, w);
      const Pose s = symmetry_from_rowmajor(m.data(), kMillimetre, w);
      if (!is_identity_pose(s)) o.symmetries.push_back(s);
    }
    if (!o.symmetries.empty()) o.symmetry = Symmetry::Discrete;
  }
  if (info.contains("symmetries_continuous")) {
    const json& list = info["symmetries_continuous"];
    if (!list.is_array()) fail(SRP_E_FORMAT, where + ".symmetries_continuous: expected an array");
    // One axis is all the model can express; BOP objects have at most one.
    if (!list.empty()) {
      const std::string w = where + ".symmetries_continuous[0]";
      if (!list[0].is_object() || !list[0].contains("axis"))
        fail(SRP_E_FORMAT, w + ": expected {\"axis\": [x, y, z], \"offset\": [x, y, z]}");
      const std::vector<double> a = numbers(list[0]["axis"], 3, w + ".axis");
      const Eigen::Vector3d axis(a[0], a[1], a[2]);
      if (axis.norm() < 1e-9) fail(SRP_E_FORMAT, w + ".axis: axis has zero length");
      if (list[0].contains("offset")) {
        const std::vector<double> off = numbers(list[0]["offset"], 3, w + ".offset");
        if (Eigen::Vector3d(off[0], off[1], off[2]).norm() > 1e-3)
          fail(SRP_E_FORMAT, w + ".offset: must be 0 (the symmetry axis has to pass through the model origin)");
      }
      o.symmetry = Symmetry::Continuous;
      o.symmetry_axis = axis.normalized();
    }
  }
}

}  // namespace

Catalog load_bop_models(const std::string& directory, const CatalogOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string info_path = (fs::path(directory) / "models_info.json").string();
  if (!fs::exists(info_path, ec)) fail(SRP_E_NOT_FOUND, info_path + ": no such file (not a BOP models folder)");
  std::ifstream in(info_path, std::ios::binary);
  if (!in) fail(SRP_E_IO, info_path + ": cannot open for reading");
  std::stringstream text;
  text << in.rdbuf();
  json root;
  try {
    root = json::parse(text.str());
  } catch (const json::parse_error& e) {
    fail(SRP_E_FORMAT, info_path + ": malformed JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  } catch (const json::exception& e) {  // out_of_range: a number such as 1e999 overflows a double
    fail(SRP_E_FORMAT, info_path + ": malformed JSON: " + e.what());
  }
  if (!root.is_object()) fail(SRP_E_FORMAT, info_path + ": expected an object keyed by object id");

  // JSON object keys sort as strings ("10" < "5"); the catalog lists ids in numeric order.
  std::vector<std::pair<int, std::string>> ids;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const int id = parse_id(it.key());
    if (id < 0) fail(SRP_E_FORMAT, info_path + ": key '" + it.key() + "': not an object id (a positive integer)");
    ids.emplace_back(id, it.key());
  }
  std::sort(ids.begin(), ids.end());
  for (size_t i = 1; i < ids.size(); ++i)
    if (ids[i].first == ids[i - 1].first)
      fail(SRP_E_FORMAT, info_path + ": keys '" + ids[i - 1].second + "' and '" + ids[i].second +
                             "' are the same object id " + std::to_string(ids[i].first));

  Catalog catalog;
  for (const auto& [id, key] : ids) {
    const std::string where = info_path + ": [\"" + key + "\"]";
    const json& info = root[key];
    if (!info.is_object()) fail(SRP_E_FORMAT, where + ": expected an object");
    ObjectModel o;
    o.id = id;
    char file[32];
    std::snprintf(file, sizeof file, "obj_%06d", id);
    o.name = file;
    if (info.contains("name")) {
      if (!info["name"].is_string()) fail(SRP_E_FORMAT, where + ".name: expected a string");
      o.name = info["name"].get<std::string>();
    }
    o.unit_scale = kMillimetre;
    parse_symmetries(info, where, o);
    o.mesh_path = (fs::path(directory) / (std::string(file) + ".ply")).lexically_normal().string();
    if (!fs::exists(o.mesh_path, ec))
      fail(SRP_E_NOT_FOUND, where + ": no mesh file '" + o.mesh_path + "'");
    try {
      o.mesh = load_mesh(o.mesh_path, o.unit_scale);
      finish_object(o, options);
    } catch (const Error& e) {
      fail(e.code(), where + ": " + e.what());
    }
    catalog.objects.push_back(std::move(o));
  }
  return catalog;
}

}  // namespace srp
