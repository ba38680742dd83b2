// BOP symmetry fields (see bop_symmetries.hpp).
#include "model/bop_symmetries.hpp"

#include "core/error.hpp"
#include "core/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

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

double mm(double metres) { return std::round(metres * 1e9) / 1e6; }  // rounded to 1 nm

}  // namespace

void parse_bop_symmetries(const json& info, const std::string& where, ObjectModel& o) {
  o.symmetry = Symmetry::None;
  o.symmetries.clear();
  o.symmetry_axis = Eigen::Vector3d(0, 0, 1);
  o.symmetry_axis_point = Eigen::Vector3d::Zero();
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
        o.symmetry_axis_point = Eigen::Vector3d(off[0], off[1], off[2]) * kMillimetre;
      }
      o.symmetry = Symmetry::Continuous;
      o.symmetry_axis = axis.normalized();
    }
  }
}

json bop_symmetry_fields(const ObjectModel& o) {
  json info = json::object();
  if (o.symmetry == Symmetry::Continuous) {
    const Eigen::Vector3d a = o.symmetry_axis.normalized(), p = o.symmetry_axis_point;
    info["symmetries_continuous"] = json::array({{{"axis", {a.x(), a.y(), a.z()}}, {"offset", {mm(p.x()), mm(p.y()), mm(p.z())}}}});
  }
  if (!o.symmetries.empty()) {
    json list = json::array();
    for (const Pose& s : o.symmetries) {
      json m = json::array();
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
          double v = s.matrix()(r, c);
          if (c == 3 && r < 3) v = mm(v);
          if (std::abs(v) < 1e-12) v = 0;
          m.push_back(v);
        }
      list.push_back(m);
    }
    info["symmetries_discrete"] = list;
  }
  return info;
}

std::vector<std::pair<int, json>> read_models_info(const std::string& path) {
  const json root = read_json_file(path);
  if (!root.is_object()) fail(SRP_E_FORMAT, path + ": expected an object keyed by object id");
  // JSON object keys sort as strings ("10" < "5"); the entries come back in numeric order.
  std::vector<std::pair<int, json>> out;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const int id = parse_id(it.key());
    if (id < 0) fail(SRP_E_FORMAT, path + ": key '" + it.key() + "': not an object id (a positive integer)");
    if (!it.value().is_object()) fail(SRP_E_FORMAT, path + ": [\"" + it.key() + "\"]: expected an object");
    out.emplace_back(id, it.value());
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t i = 1; i < out.size(); ++i)
    if (out[i].first == out[i - 1].first)
      fail(SRP_E_FORMAT, path + ": two keys name the same object id " + std::to_string(out[i].first));
  return out;
}

void apply_symmetry_file(const std::string& path, Catalog& catalog) {
  for (const auto& [id, entry] : read_models_info(path)) {
    ObjectModel* o = nullptr;
    for (ObjectModel& m : catalog.objects)
      if (m.id == id) o = &m;
    if (!o) fail(SRP_E_INVALID_ARG, path + ": object id " + std::to_string(id) + " is not in the catalog");
    parse_bop_symmetries(entry, path + ": [\"" + std::to_string(id) + "\"]", *o);
  }
}

void write_symmetry_file(const Catalog& catalog, const std::string& path) {
  std::vector<const ObjectModel*> sorted;
  for (const auto& o : catalog.objects) sorted.push_back(&o);
  std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->id < b->id; });
  std::string text = "{";
  for (size_t k = 0; k < sorted.size(); ++k) {
    json info = bop_symmetry_fields(*sorted[k]);
    info["name"] = sorted[k]->name;
    text += std::string(k ? ",\n  " : "\n  ") + "\"" + std::to_string(sorted[k]->id) + "\": " + info.dump();
  }
  text += "\n}\n";
  std::ofstream out(path, std::ios::binary);
  if (!out) fail(SRP_E_IO, path + ": cannot open for writing");
  out << text;
  if (!out) fail(SRP_E_IO, path + ": write failed");
}

}  // namespace srp
