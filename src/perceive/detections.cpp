// Detections JSON (format in detections.hpp) and validation against an image and a catalog.
#include "perceive/detections.hpp"

#include "core/error.hpp"
#include "model/catalog.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace srp {
namespace {

using nlohmann::json;

std::string field(const std::string& what, size_t i, const char* name) {
  std::string s = what + ": detections[" + std::to_string(i) + "]";
  if (name && *name) s += std::string(".") + name;
  return s;
}

double number(const json& v, const std::string& where) {
  if (!v.is_number()) fail(SRP_E_FORMAT, where + ": expected a number, found " + v.type_name());
  return v.get<double>();
}

int parse_id(const std::string& key, const std::string& where) {
  size_t pos = 0;
  long long id = 0;
  try {
    id = std::stoll(key, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != key.size() || key.empty() || id < INT32_MIN || id > INT32_MAX)
    fail(SRP_E_FORMAT, where + ": key \"" + key + "\" is not an integer object id");
  return int(id);
}

}  // namespace

int Detection::best_label() const {
  int best = 0;
  double s = -1;
  for (const auto& [id, score] : scores)
    if (score > s) {  // map order: ties keep the smaller id
      s = score;
      best = id;
    }
  return best;
}

double Detection::best_score() const {
  double s = 0;
  for (const auto& kv : scores) s = std::max(s, kv.second);
  return s;
}

std::vector<Detection> parse_detections_json(const std::string& text, const std::string& what) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    fail(SRP_E_FORMAT, what + ": not valid JSON (" + e.what() + ")");
  }
  if (!doc.is_object()) fail(SRP_E_FORMAT, what + ": expected a JSON object with \"detections\"");
  for (const auto& [key, value] : doc.items())
    if (key != "detections" && key != "comment") fail(SRP_E_FORMAT, what + ": unknown key \"" + key + "\"");
  const auto it = doc.find("detections");
  if (it == doc.end()) fail(SRP_E_FORMAT, what + ": missing field \"detections\"");
  if (!it->is_array()) fail(SRP_E_FORMAT, what + ": detections: expected an array");
  std::vector<Detection> out;
  for (size_t i = 0; i < it->size(); ++i) {
    const json& d = (*it)[i];
    if (!d.is_object()) fail(SRP_E_FORMAT, field(what, i, "") + ": expected an object");
    for (const auto& [key, value] : d.items())
      if (key != "bbox" && key != "scores" && key != "label" && key != "score" && key != "comment")
        fail(SRP_E_FORMAT, field(what, i, "") + ": unknown key \"" + key + "\"");
    Detection det;
    const auto bb = d.find("bbox");
    if (bb == d.end()) fail(SRP_E_FORMAT, field(what, i, "") + ": missing field \"bbox\"");
    if (!bb->is_array() || bb->size() != 4)
      fail(SRP_E_FORMAT, field(what, i, "bbox") + ": expected 4 numbers [x, y, w, h]");
    double b[4];
    for (int k = 0; k < 4; ++k) {
      b[k] = number((*bb)[size_t(k)], field(what, i, "bbox"));
      if (!std::isfinite(b[k])) fail(SRP_E_INVALID_ARG, field(what, i, "bbox") + ": value is not finite");
    }
    if (!(b[2] > 0 && b[3] > 0)) fail(SRP_E_INVALID_ARG, field(what, i, "bbox") + ": width and height must be > 0");
    if (std::fabs(b[0]) > 1e7 || std::fabs(b[1]) > 1e7 || b[2] > 1e7 || b[3] > 1e7)
      fail(SRP_E_INVALID_ARG, field(what, i, "bbox") + ": value out of range");
    // Round outwards to whole pixels.
    const double x0 = std::floor(b[0]), y0 = std::floor(b[1]);
    det.box = {int(x0), int(y0), int(std::ceil(b[0] + b[2]) - x0), int(std::ceil(b[1] + b[3]) - y0)};
    const auto sc = d.find("scores");
    const auto lb = d.find("label");
    if ((sc != d.end()) == (lb != d.end()))
      fail(SRP_E_FORMAT, field(what, i, "") + ": needs exactly one of \"scores\" or \"label\"");
    if (sc != d.end()) {
      if (!sc->is_object() || sc->empty())
        fail(SRP_E_FORMAT, field(what, i, "scores") + ": expected a non-empty object {\"id\": score}");
      if (d.find("score") != d.end())
        fail(SRP_E_FORMAT, field(what, i, "score") + ": only allowed with \"label\"");
      for (const auto& [key, value] : sc->items()) {
        const std::string where = field(what, i, "scores") + "." + key;
        det.scores[parse_id(key, where)] = number(value, where);
      }
    } else {
      if (!lb->is_number_integer()) fail(SRP_E_FORMAT, field(what, i, "label") + ": expected an integer object id");
      const int64_t id = lb->get<int64_t>();
      if (id < INT32_MIN || id > INT32_MAX) fail(SRP_E_FORMAT, field(what, i, "label") + ": integer out of range");
      const auto s = d.find("score");
      det.scores[int(id)] = s == d.end() ? 1.0 : number(*s, field(what, i, "score"));
    }
    out.push_back(std::move(det));
  }
  return out;
}

std::vector<Detection> read_detections(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(SRP_E_NOT_FOUND, "detections file '" + path + "' does not exist");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(SRP_E_IO, "detections file '" + path + "' could not be opened for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) fail(SRP_E_IO, "detections file '" + path + "' could not be read");
  return parse_detections_json(ss.str(), path);
}

std::string detections_to_json(const std::vector<Detection>& detections) {
  json arr = json::array();
  for (const Detection& d : detections) {
    json scores = json::object();
    for (const auto& [id, s] : d.scores) scores[std::to_string(id)] = s;
    arr.push_back({{"bbox", {d.box.x, d.box.y, d.box.w, d.box.h}}, {"scores", scores}});
  }
  return json{{"detections", arr}}.dump(2) + "\n";
}

void write_detections(const std::vector<Detection>& detections, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) fail(SRP_E_IO, "detections file '" + path + "' could not be opened for writing");
  out << detections_to_json(detections);
  if (!out) fail(SRP_E_IO, "detections file '" + path + "' could not be written");
}

void validate_detections(std::vector<Detection>& detections, int width, int height, const Catalog& catalog,
                         const std::string& what) {
  for (size_t i = 0; i < detections.size(); ++i) {
    Detection& d = detections[i];
    if (d.box.w <= 0 || d.box.h <= 0)
      fail(SRP_E_INVALID_ARG, field(what, i, "bbox") + ": width and height must be > 0");
    const long long x1 = (long long)d.box.x + d.box.w, y1 = (long long)d.box.y + d.box.h;
    if (d.box.x >= width || d.box.y >= height || x1 <= 0 || y1 <= 0)
      fail(SRP_E_INVALID_ARG, field(what, i, "bbox") + ": box [" + std::to_string(d.box.x) + ", " +
                                  std::to_string(d.box.y) + ", " + std::to_string(d.box.w) + ", " +
                                  std::to_string(d.box.h) + "] lies outside the " + std::to_string(width) +
                                  "x" + std::to_string(height) + " image");
    const int cx0 = std::max(d.box.x, 0), cy0 = std::max(d.box.y, 0);
    d.box = {cx0, cy0, int(std::min<long long>(x1, width) - cx0), int(std::min<long long>(y1, height) - cy0)};
    if (d.scores.empty()) fail(SRP_E_INVALID_ARG, field(what, i, "scores") + ": no class scores");
    for (const auto& [id, s] : d.scores) {
      const std::string where = field(what, i, "scores") + "[" + std::to_string(id) + "]";
      if (!std::isfinite(s)) fail(SRP_E_INVALID_ARG, where + ": score is not finite");
      if (s < 0) fail(SRP_E_INVALID_ARG, where + ": score must be >= 0 (got " + std::to_string(s) + ")");
      if (catalog.index_of(id) < 0)
        fail(SRP_E_NOT_FOUND, field(what, i, "label") + ": object id " + std::to_string(id) + " is not in the catalog");
    }
  }
}

double box_iou(const Box& a, const Box& b) {
  const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const int x1 = std::min(a.x + a.w, b.x + b.w), y1 = std::min(a.y + a.h, b.y + b.h);
  if (x1 <= x0 || y1 <= y0 || a.w <= 0 || a.h <= 0 || b.w <= 0 || b.h <= 0) return 0;
  const double inter = double(x1 - x0) * double(y1 - y0);
  return inter / (double(a.w) * a.h + double(b.w) * b.h - inter);
}

}  // namespace srp
