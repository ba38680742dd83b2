// Detections from ground truth (see gt_detections.hpp).
#include "sim/gt_detections.hpp"

#include "core/error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace srp::sim {

std::vector<Detection> detections_from_gt(const std::vector<BopGt>& gt, const std::vector<BopGtInfo>& info,
                                          const std::vector<int>& catalog_ids, int width, int height,
                                          const DetectionNoise& noise, Rng& rng) {
  if (gt.size() != info.size())
    fail(SRP_E_INVALID_ARG, "detections_from_gt: " + std::to_string(gt.size()) + " GT poses but " +
                                std::to_string(info.size()) + " GT info entries");
  std::vector<Detection> out;
  for (size_t i = 0; i < gt.size(); ++i) {
    const auto& b = info[i].bbox_visib;
    const double jitter[4] = {rng.normal(), rng.normal(), rng.normal(), rng.normal()};
    const double u_conf = rng.uniform(), u_label = rng.uniform(), u_score = rng.uniform();
    if (info[i].visib_fract < noise.min_visib_fract || b[2] <= 0 || b[3] <= 0) continue;
    Detection d;
    d.obj_id = gt[i].obj_id;
    double x0 = b[0] + noise.jitter * b[2] * jitter[0], y0 = b[1] + noise.jitter * b[3] * jitter[1];
    double x1 = b[0] + b[2] + noise.jitter * b[2] * jitter[2], y1 = b[1] + b[3] + noise.jitter * b[3] * jitter[3];
    x0 = std::clamp(x0, 0.0, double(width - 1));
    x1 = std::clamp(x1, x0 + 1, double(width));
    y0 = std::clamp(y0, 0.0, double(height - 1));
    y1 = std::clamp(y1, y0 + 1, double(height));
    d.bbox = {x0, y0, x1 - x0, y1 - y0};
    if (u_conf < noise.confusion && catalog_ids.size() > 1) {
      // A wrong id, uniformly among the others.
      std::vector<int> others;
      for (int id : catalog_ids)
        if (id != d.obj_id) others.push_back(id);
      d.obj_id = others[std::min(others.size() - 1, size_t(u_label * double(others.size())))];
    }
    // Scores in [0.5, 1), more visible instances scoring higher.
    d.score = 0.5 + 0.4 * info[i].visib_fract + 0.1 * u_score * 0.999;
    out.push_back(d);
  }
  for (int k = 0; k < noise.false_positives && !catalog_ids.empty(); ++k) {
    Detection d;
    d.obj_id = catalog_ids[size_t(rng.uniform_int(0, int(catalog_ids.size()) - 1))];
    const double bw = rng.uniform(20, 120), bh = rng.uniform(20, 120);
    d.bbox = {rng.uniform(0, std::max(1.0, width - bw)), rng.uniform(0, std::max(1.0, height - bh)), bw, bh};
    d.score = rng.uniform(0.05, 0.5);
    out.push_back(d);
  }
  std::stable_sort(out.begin(), out.end(), [](const Detection& a, const Detection& b) { return a.score > b.score; });
  return out;
}

void write_detections_json(const std::map<int, std::vector<Detection>>& detections, const std::string& path) {
  // One image per line, like the BOP toolkit's files.
  std::string text = "{";
  bool first = true;
  for (const auto& [im, list] : detections) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& d : list) {
      auto r = [](double v) { return std::round(v * 100) / 100; };  // centipixels: stable text
      arr.push_back({{"obj_id", d.obj_id}, {"bbox", {r(d.bbox[0]), r(d.bbox[1]), r(d.bbox[2]), r(d.bbox[3])}},
                     {"score", std::round(d.score * 1e6) / 1e6}});
    }
    text += std::string(first ? "\n  " : ",\n  ") + "\"" + std::to_string(im) + "\": " + arr.dump();
    first = false;
  }
  text += "\n}\n";
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) fail(SRP_E_IO, "'" + path + "' could not be opened for writing");
  out << text;
  if (!out) fail(SRP_E_IO, "'" + path + "' could not be written");
}

std::map<int, std::vector<Detection>> read_detections_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(SRP_E_NOT_FOUND, "'" + path + "' could not be opened");
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ss.str());
  } catch (const nlohmann::json::exception& e) {
    fail(SRP_E_FORMAT, path + ": malformed JSON: " + e.what());
  }
  if (!j.is_object()) fail(SRP_E_FORMAT, path + ": expected an object keyed by image id");
  std::map<int, std::vector<Detection>> out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    int im = -1;
    try {
      size_t used = 0;
      im = std::stoi(it.key(), &used);
      if (used != it.key().size() || im < 0) im = -1;
    } catch (...) {
    }
    if (im < 0) fail(SRP_E_FORMAT, path + ": key \"" + it.key() + "\" is not an image id");
    if (!it.value().is_array()) fail(SRP_E_FORMAT, path + ": \"" + it.key() + "\": expected an array");
    auto& list = out[im];
    for (size_t k = 0; k < it.value().size(); ++k) {
      const auto& e = it.value()[k];
      const std::string where = path + ": \"" + it.key() + "\"[" + std::to_string(k) + "]";
      if (!e.is_object() || !e.contains("obj_id") || !e["obj_id"].is_number_integer())
        fail(SRP_E_FORMAT, where + ".obj_id: missing or not an integer");
      if (!e.contains("bbox") || !e["bbox"].is_array() || e["bbox"].size() != 4)
        fail(SRP_E_FORMAT, where + ".bbox: expected [x, y, w, h]");
      Detection d;
      d.obj_id = e["obj_id"].get<int>();
      for (int c = 0; c < 4; ++c) {
        if (!e["bbox"][size_t(c)].is_number()) fail(SRP_E_FORMAT, where + ".bbox[" + std::to_string(c) + "]: not a number");
        d.bbox[size_t(c)] = e["bbox"][size_t(c)].get<double>();
      }
      if (e.contains("score")) {
        if (!e["score"].is_number()) fail(SRP_E_FORMAT, where + ".score: not a number");
        d.score = e["score"].get<double>();
      }
      list.push_back(d);
    }
  }
  return out;
}

}  // namespace srp::sim
