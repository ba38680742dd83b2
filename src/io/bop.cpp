// BOP scene files (scene_camera.json, scene_gt.json, scene_gt_info.json) and the BOP results CSV.
// Files are in millimetres, memory in metres. Writers lay files out like the BOP toolkit's
// save_json (one image per line / one object per line) with numbers in shortest round-trip form,
// so read(write(x)) reproduces x to the last bit and the bytes are deterministic.
#include "io/bop.hpp"

#include "core/error.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace srp {
namespace {

using nlohmann::json;

std::string read_text(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(SRP_E_NOT_FOUND, "'" + path + "' does not exist");
  if (std::filesystem::is_directory(path, ec)) fail(SRP_E_IO, "'" + path + "' is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(SRP_E_IO, "'" + path + "' could not be opened for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) fail(SRP_E_IO, "'" + path + "' could not be read");
  return ss.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) fail(SRP_E_IO, "'" + path + "' could not be opened for writing");
  out.write(text.data(), std::streamsize(text.size()));
  out.close();
  if (!out) fail(SRP_E_IO, "'" + path + "' could not be written");
}

json parse_json(const std::string& path) {
  const std::string text = read_text(path);
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    fail(SRP_E_FORMAT, path + ": malformed JSON: " + e.what());
  }
}

// A top-level BOP file: an object keyed by image id ("1", "42", ...).
int image_id(const std::string& key, const std::string& path) {
  int id = 0;
  const char* b = key.data();
  const char* e = b + key.size();
  const auto r = std::from_chars(b, e, id);
  if (key.empty() || r.ec != std::errc() || r.ptr != e || id < 0)
    fail(SRP_E_FORMAT, path + ": key \"" + key + "\" is not a non-negative integer image id");
  return id;
}

const json& top_object(const json& j, const std::string& path) {
  if (!j.is_object()) fail(SRP_E_FORMAT, path + ": expected a JSON object keyed by image id, found " + j.type_name());
  return j;
}

const json* find(const json& obj, const char* field) {
  const auto it = obj.find(field);
  return it == obj.end() ? nullptr : &*it;
}

const json& require(const json& obj, const char* field, const std::string& ctx) {
  const json* v = find(obj, field);
  if (!v) fail(SRP_E_FORMAT, ctx + ": missing field \"" + field + "\"");
  return *v;
}

double number(const json& v, const std::string& ctx) {
  if (!v.is_number()) fail(SRP_E_FORMAT, ctx + ": expected a number, found " + v.type_name());
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(SRP_E_FORMAT, ctx + ": value is not finite");
  return d;
}

// Integers may be written as 18265 or 18265.0 (numpy floats); anything else is an error.
int integer(const json& v, const std::string& ctx) {
  if (v.is_number_integer()) {
    const auto i = v.get<int64_t>();
    if (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(INT32_MAX))
      fail(SRP_E_FORMAT, ctx + ": integer out of range");
    if (i < INT32_MIN || i > INT32_MAX) fail(SRP_E_FORMAT, ctx + ": integer out of range");
    return int(i);
  }
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (std::isfinite(d) && d == std::floor(d) && d >= INT32_MIN && d <= INT32_MAX) return int(d);
    fail(SRP_E_FORMAT, ctx + ": expected an integer, found " + v.dump());
  }
  fail(SRP_E_FORMAT, ctx + ": expected an integer, found " + v.type_name());
}

template <size_t N>
std::array<double, N> numbers(const json& v, const std::string& ctx) {
  if (!v.is_array()) fail(SRP_E_FORMAT, ctx + ": expected an array of " + std::to_string(N) + " numbers, found " + v.type_name());
  if (v.size() != N)
    fail(SRP_E_FORMAT, ctx + ": expected " + std::to_string(N) + " numbers, found " + std::to_string(v.size()));
  std::array<double, N> out{};
  for (size_t i = 0; i < N; ++i) out[i] = number(v[i], ctx + "[" + std::to_string(i) + "]");
  return out;
}

template <size_t N>
std::array<int, N> integers(const json& v, const std::string& ctx) {
  if (!v.is_array()) fail(SRP_E_FORMAT, ctx + ": expected an array of " + std::to_string(N) + " integers, found " + v.type_name());
  if (v.size() != N)
    fail(SRP_E_FORMAT, ctx + ": expected " + std::to_string(N) + " integers, found " + std::to_string(v.size()));
  std::array<int, N> out{};
  for (size_t i = 0; i < N; ++i) out[i] = integer(v[i], ctx + "[" + std::to_string(i) + "]");
  return out;
}

// R (row-major) and t (millimetres) to a pose in metres.
Pose pose_from_bop(const json& obj, const char* r_field, const char* t_field, const std::string& ctx) {
  const auto r = numbers<9>(require(obj, r_field, ctx), ctx + ": " + r_field);
  auto t = numbers<3>(require(obj, t_field, ctx), ctx + ": " + t_field);
  for (double& x : t) x /= 1000.0;
  return pose_from_rt(r.data(), t.data());
}

void require_finite(const Pose& pose, const std::string& ctx) {
  if (!pose.matrix().allFinite()) fail(SRP_E_INVALID_ARG, ctx + ": pose is not finite");
}

json rotation_json(const Pose& pose) {
  json r = json::array();
  const Eigen::Matrix3d m = pose.linear();
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r.push_back(m(i, k));
  return r;
}

json translation_mm_json(const Pose& pose) {
  const Eigen::Vector3d t = pose.translation() * 1000.0;
  return json::array({t.x(), t.y(), t.z()});
}

// BOP-toolkit-style layout: top-level keys in numeric order, one image per line, or for lists one
// element per line.
std::string layout_images(const std::map<int, json>& images) {
  if (images.empty()) return "{}\n";
  std::string out = "{\n";
  size_t n = 0;
  for (const auto& [id, value] : images) {
    out += "  \"" + std::to_string(id) + "\": ";
    if (value.is_array() && !value.empty()) {
      out += "[\n";
      for (size_t i = 0; i < value.size(); ++i) {
        out += "    " + value[i].dump();
        out += i + 1 < value.size() ? ",\n" : "\n";
      }
      out += "  ]";
    } else {
      out += value.dump();
    }
    out += ++n < images.size() ? ",\n" : "\n";
  }
  out += "}\n";
  return out;
}

std::string image_ctx(const std::string& path, const std::string& key) { return path + ": image " + key; }
std::string object_ctx(const std::string& path, const std::string& key, size_t i) {
  return path + ": image " + key + "[" + std::to_string(i) + "]";
}

}  // namespace

// ---- scene_camera.json --------------------------------------------------------------------------

std::map<int, BopCamera> read_scene_camera(const std::string& path) {
  const json j = parse_json(path);
  std::map<int, BopCamera> out;
  for (const auto& [key, value] : top_object(j, path).items()) {
    const int id = image_id(key, path);
    const std::string ctx = image_ctx(path, key);
    if (!value.is_object()) fail(SRP_E_FORMAT, ctx + ": expected an object, found " + value.type_name());
    BopCamera cam;
    const auto k = numbers<9>(require(value, "cam_K", ctx), ctx + ": cam_K");
    cam.camera.fx = k[0];
    cam.camera.cx = k[2];
    cam.camera.fy = k[4];
    cam.camera.cy = k[5];
    if (!(k[0] > 0) || !(k[4] > 0))
      fail(SRP_E_FORMAT, ctx + ": cam_K has focal lengths " + std::to_string(k[0]) + ", " + std::to_string(k[4]) +
                             " (must be > 0)");
    if (k[1] != 0 || k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1)
      fail(SRP_E_FORMAT, ctx + ": cam_K is not of the form [fx 0 cx; 0 fy cy; 0 0 1]");
    if (const json* ds = find(value, "depth_scale")) {
      cam.depth_scale = number(*ds, ctx + ": depth_scale");
      if (!(cam.depth_scale > 0)) fail(SRP_E_FORMAT, ctx + ": depth_scale must be > 0");
    }
    if (const json* w = find(value, "width")) cam.camera.width = integer(*w, ctx + ": width");
    if (const json* h = find(value, "height")) cam.camera.height = integer(*h, ctx + ": height");
    if (cam.camera.width < 0 || cam.camera.height < 0) fail(SRP_E_FORMAT, ctx + ": width/height must be >= 0");
    const bool has_r = find(value, "cam_R_w2c"), has_t = find(value, "cam_t_w2c");
    if (has_r != has_t)
      fail(SRP_E_FORMAT, ctx + ": cam_R_w2c and cam_t_w2c must both be present or both absent");
    if (has_r) cam.camera_from_world = pose_from_bop(value, "cam_R_w2c", "cam_t_w2c", ctx);
    out[id] = cam;
  }
  return out;
}

void write_scene_camera(const std::map<int, BopCamera>& cameras, const std::string& path) {
  std::map<int, json> images;
  for (const auto& [id, cam] : cameras) {
    const std::string ctx = "scene_camera image " + std::to_string(id);
    const Camera& c = cam.camera;
    if (!std::isfinite(c.fx) || !std::isfinite(c.fy) || !std::isfinite(c.cx) || !std::isfinite(c.cy))
      fail(SRP_E_INVALID_ARG, ctx + ": camera intrinsics are not finite");
    if (!std::isfinite(cam.depth_scale)) fail(SRP_E_INVALID_ARG, ctx + ": depth_scale is not finite");
    json j;
    j["cam_K"] = json::array({c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0});
    j["depth_scale"] = cam.depth_scale;
    if (c.width > 0) j["width"] = c.width;
    if (c.height > 0) j["height"] = c.height;
    if (cam.camera_from_world) {
      require_finite(*cam.camera_from_world, ctx + ": camera_from_world");
      j["cam_R_w2c"] = rotation_json(*cam.camera_from_world);
      j["cam_t_w2c"] = translation_mm_json(*cam.camera_from_world);
    }
    images[id] = std::move(j);
  }
  write_text(path, layout_images(images));
}

// ---- scene_gt.json ------------------------------------------------------------------------------

std::map<int, std::vector<BopGt>> read_scene_gt(const std::string& path) {
  const json j = parse_json(path);
  std::map<int, std::vector<BopGt>> out;
  for (const auto& [key, value] : top_object(j, path).items()) {
    const int id = image_id(key, path);
    if (!value.is_array()) fail(SRP_E_FORMAT, image_ctx(path, key) + ": expected an array, found " + value.type_name());
    std::vector<BopGt> list;
    list.reserve(value.size());
    for (size_t i = 0; i < value.size(); ++i) {
      const std::string ctx = object_ctx(path, key, i);
      const json& o = value[i];
      if (!o.is_object()) fail(SRP_E_FORMAT, ctx + ": expected an object, found " + o.type_name());
      BopGt gt;
      gt.obj_id = integer(require(o, "obj_id", ctx), ctx + ": obj_id");
      gt.camera_from_model = pose_from_bop(o, "cam_R_m2c", "cam_t_m2c", ctx);
      list.push_back(gt);
    }
    out[id] = std::move(list);
  }
  return out;
}

void write_scene_gt(const std::map<int, std::vector<BopGt>>& gt, const std::string& path) {
  std::map<int, json> images;
  for (const auto& [id, list] : gt) {
    json arr = json::array();
    for (size_t i = 0; i < list.size(); ++i) {
      require_finite(list[i].camera_from_model,
                     "scene_gt image " + std::to_string(id) + "[" + std::to_string(i) + "]: camera_from_model");
      json o;
      o["cam_R_m2c"] = rotation_json(list[i].camera_from_model);
      o["cam_t_m2c"] = translation_mm_json(list[i].camera_from_model);
      o["obj_id"] = list[i].obj_id;
      arr.push_back(std::move(o));
    }
    images[id] = std::move(arr);
  }
  write_text(path, layout_images(images));
}

// ---- scene_gt_info.json -------------------------------------------------------------------------

std::map<int, std::vector<BopGtInfo>> read_scene_gt_info(const std::string& path) {
  const json j = parse_json(path);
  std::map<int, std::vector<BopGtInfo>> out;
  for (const auto& [key, value] : top_object(j, path).items()) {
    const int id = image_id(key, path);
    if (!value.is_array()) fail(SRP_E_FORMAT, image_ctx(path, key) + ": expected an array, found " + value.type_name());
    std::vector<BopGtInfo> list;
    list.reserve(value.size());
    for (size_t i = 0; i < value.size(); ++i) {
      const std::string ctx = object_ctx(path, key, i);
      const json& o = value[i];
      if (!o.is_object()) fail(SRP_E_FORMAT, ctx + ": expected an object, found " + o.type_name());
      // Every field is optional: datasets differ in what they provide (YCB-V dev has no visib_fract).
      BopGtInfo info;
      if (const json* v = find(o, "bbox_obj")) info.bbox_obj = integers<4>(*v, ctx + ": bbox_obj");
      if (const json* v = find(o, "bbox_visib")) info.bbox_visib = integers<4>(*v, ctx + ": bbox_visib");
      if (const json* v = find(o, "px_count_all")) info.px_count_all = integer(*v, ctx + ": px_count_all");
      if (const json* v = find(o, "px_count_valid")) info.px_count_valid = integer(*v, ctx + ": px_count_valid");
      if (const json* v = find(o, "px_count_visib")) info.px_count_visib = integer(*v, ctx + ": px_count_visib");
      if (const json* v = find(o, "visib_fract")) {
        info.visib_fract = number(*v, ctx + ": visib_fract");
        info.visib_fract_known = true;
      } else if (info.px_count_all > 0) {
        // BOP's definition, when the counts it derives from are there.
        info.visib_fract = double(info.px_count_visib) / double(info.px_count_all);
        info.visib_fract_known = true;
      }
      list.push_back(info);
    }
    out[id] = std::move(list);
  }
  return out;
}

void write_scene_gt_info(const std::map<int, std::vector<BopGtInfo>>& info, const std::string& path) {
  std::map<int, json> images;
  for (const auto& [id, list] : info) {
    json arr = json::array();
    for (size_t i = 0; i < list.size(); ++i) {
      const BopGtInfo& g = list[i];
      if (!std::isfinite(g.visib_fract))
        fail(SRP_E_INVALID_ARG, "scene_gt_info image " + std::to_string(id) + "[" + std::to_string(i) +
                                    "]: visib_fract is not finite");
      json o;
      o["bbox_obj"] = g.bbox_obj;
      o["bbox_visib"] = g.bbox_visib;
      o["px_count_all"] = g.px_count_all;
      o["px_count_valid"] = g.px_count_valid;
      o["px_count_visib"] = g.px_count_visib;
      o["visib_fract"] = g.visib_fract;
      arr.push_back(std::move(o));
    }
    images[id] = std::move(arr);
  }
  write_text(path, layout_images(images));
}

// ---- results CSV --------------------------------------------------------------------------------

namespace {

constexpr const char* kCsvHeader = "scene_id,im_id,obj_id,score,R,t,time";
constexpr const char* kCsvFields[7] = {"scene_id", "im_id", "obj_id", "score", "R", "t", "time"};

bool is_space(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && (is_space(s.back()) || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

struct CsvField {
  std::string_view text;
  size_t column;  // 1-based character column where the field starts
};

[[noreturn]] void csv_fail(const std::string& path, size_t line, size_t column, const char* field,
                           const std::string& msg) {
  fail(SRP_E_FORMAT, path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": field " + field +
                         ": " + msg);
}

// Locale-independent number parsing (std::from_chars), the whole token must be consumed.
double csv_double(std::string_view tok, const std::string& path, size_t line, size_t col, const char* field) {
  double d = 0;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), d);
  if (tok.empty() || r.ec != std::errc() || r.ptr != tok.data() + tok.size())
    csv_fail(path, line, col, field, "expected a number, found \"" + std::string(tok) + "\"");
  if (!std::isfinite(d)) csv_fail(path, line, col, field, "value is not finite");
  return d;
}

int csv_int(std::string_view tok, const std::string& path, size_t line, size_t col, const char* field) {
  int v = 0;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (tok.empty() || r.ec != std::errc() || r.ptr != tok.data() + tok.size())
    csv_fail(path, line, col, field, "expected an integer, found \"" + std::string(tok) + "\"");
  return v;
}

// Space-separated numbers of one field (R or t); `col` points at the field.
template <size_t N>
std::array<double, N> csv_numbers(const CsvField& f, const std::string& path, size_t line, const char* field) {
  std::array<double, N> out{};
  size_t n = 0, i = 0;
  const std::string_view s = f.text;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    if (i >= s.size()) break;
    size_t j = i;
    while (j < s.size() && !is_space(s[j])) ++j;
    if (n == N)
      csv_fail(path, line, f.column + i, field, "expected " + std::to_string(N) + " numbers, found more");
    out[n++] = csv_double(s.substr(i, j - i), path, line, f.column + i, field);
    i = j;
  }
  if (n != N)
    csv_fail(path, line, f.column, field,
             "expected " + std::to_string(N) + " space-separated numbers, found " + std::to_string(n));
  return out;
}

void append_double(std::string& out, double d) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, d);  // shortest round-trip form
  out.append(buf, r.ptr);
}

}  // namespace

std::vector<BopResult> read_results_csv(const std::string& path) {
  const std::string text = read_text(path);
  std::vector<BopResult> out;
  size_t line_no = 0, pos = 0;
  bool header_seen = false;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view raw(text.data() + pos, end - pos);
    pos = end + 1;
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    if (!header_seen) {
      std::string compact;
      for (char c : line)
        if (!is_space(c)) compact += c;
      if (compact != kCsvHeader)
        fail(SRP_E_FORMAT, path + ":" + std::to_string(line_no) + ":1: expected the header \"" + kCsvHeader +
                               "\", found \"" + std::string(line) + "\"");
      header_seen = true;
      continue;
    }
    CsvField fields[7];
    size_t n = 0, start = 0;
    const size_t offset = size_t(line.data() - raw.data());  // columns count from the raw line
    for (size_t i = 0; i <= line.size(); ++i) {
      if (i == line.size() || line[i] == ',') {
        if (n == 7)
          fail(SRP_E_FORMAT, path + ":" + std::to_string(line_no) + ":" + std::to_string(offset + i + 1) +
                                 ": expected 7 comma-separated fields, found more");
        fields[n++] = {trim(line.substr(start, i - start)), offset + start + 1};
        start = i + 1;
      }
    }
    if (n != 7)
      fail(SRP_E_FORMAT, path + ":" + std::to_string(line_no) + ":1: expected 7 comma-separated fields (" +
                             kCsvHeader + "), found " + std::to_string(n));
    BopResult r;
    r.scene_id = csv_int(fields[0].text, path, line_no, fields[0].column, kCsvFields[0]);
    r.im_id = csv_int(fields[1].text, path, line_no, fields[1].column, kCsvFields[1]);
    r.obj_id = csv_int(fields[2].text, path, line_no, fields[2].column, kCsvFields[2]);
    r.score = csv_double(fields[3].text, path, line_no, fields[3].column, kCsvFields[3]);
    const auto rot = csv_numbers<9>(fields[4], path, line_no, kCsvFields[4]);
    auto t = csv_numbers<3>(fields[5], path, line_no, kCsvFields[5]);
    r.time = csv_double(fields[6].text, path, line_no, fields[6].column, kCsvFields[6]);
    for (double& x : t) x /= 1000.0;
    r.camera_from_model = pose_from_rt(rot.data(), t.data());
    out.push_back(r);
  }
  if (!header_seen) fail(SRP_E_FORMAT, path + ": empty results file (no header \"" + kCsvHeader + "\")");
  return out;
}

void write_results_csv(const std::vector<BopResult>& results, const std::string& path) {
  std::string out = std::string(kCsvHeader) + "\n";
  for (size_t i = 0; i < results.size(); ++i) {
    const BopResult& r = results[i];
    const std::string ctx = "results[" + std::to_string(i) + "]";
    if (!std::isfinite(r.score)) fail(SRP_E_INVALID_ARG, ctx + ".score is not finite");
    if (!std::isfinite(r.time)) fail(SRP_E_INVALID_ARG, ctx + ".time is not finite");
    require_finite(r.camera_from_model, ctx + ".camera_from_model");
    out += std::to_string(r.scene_id) + "," + std::to_string(r.im_id) + "," + std::to_string(r.obj_id) + ",";
    append_double(out, r.score);
    out += ',';
    const Eigen::Matrix3d m = r.camera_from_model.linear();
    for (int k = 0; k < 9; ++k) {
      if (k) out += ' ';
      append_double(out, m(k / 3, k % 3));
    }
    out += ',';
    const Eigen::Vector3d t = r.camera_from_model.translation() * 1000.0;
    for (int k = 0; k < 3; ++k) {
      if (k) out += ' ';
      append_double(out, t[k]);
    }
    out += ',';
    append_double(out, r.time);
    out += '\n';
  }
  write_text(path, out);
}

bool counts_as_visible(const BopGtInfo& info, double min_visib_fract) {
  return info.visib_fract_known ? info.visib_fract >= min_visib_fract : info.px_count_visib >= 100;
}

std::vector<BopTarget> read_bop_targets(const std::string& path) {
  const json j = parse_json(path);
  if (!j.is_array()) fail(SRP_E_FORMAT, path + ": expected a JSON array of targets, found " + j.type_name());
  std::vector<BopTarget> out;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string ctx = path + ": target " + std::to_string(i);
    if (!j[i].is_object()) fail(SRP_E_FORMAT, ctx + ": expected an object");
    BopTarget t;
    t.scene_id = integer(require(j[i], "scene_id", ctx), ctx + ".scene_id");
    t.im_id = integer(require(j[i], "im_id", ctx), ctx + ".im_id");
    t.obj_id = integer(require(j[i], "obj_id", ctx), ctx + ".obj_id");
    t.inst_count = integer(require(j[i], "inst_count", ctx), ctx + ".inst_count");
    if (t.inst_count < 1) fail(SRP_E_FORMAT, ctx + ".inst_count: must be >= 1");
    out.push_back(t);
  }
  return out;
}

void write_bop_targets(const std::vector<BopTarget>& targets, const std::string& path) {
  json j = json::array();
  for (const BopTarget& t : targets)
    j.push_back({{"im_id", t.im_id}, {"inst_count", t.inst_count}, {"obj_id", t.obj_id}, {"scene_id", t.scene_id}});
  write_text(path, j.dump(1) + "\n");
}

}  // namespace srp
