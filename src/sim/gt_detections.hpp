// Detections made from ground truth, for benchmarking pose estimation apart from detection.
// A BENCHMARK AID, NOT A DETECTOR: it reads the answer (the GT visible boxes) and degrades it on
// purpose: box jitter, label confusion and false positives, all seeded.
//
// Detections JSON (detections_gt.json in each scene folder; the file `srp estimate --detections`
// reads), keyed by image id like the BOP scene files, boxes in pixels:
//   { "0": [ {"obj_id": 3, "bbox": [x, y, w, h], "score": 0.93}, ... ], "1": [...] }
// Sorted by score, highest first. A false positive is a box of a random catalog id at a random
// place and size with a score drawn below the true detections' range.
#pragma once

#include "io/bop.hpp"
#include "sim/rng.hpp"

#include <array>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace srp::sim {

struct Detection {
  int obj_id = 0;
  std::array<double, 4> bbox{0, 0, 0, 0};  // x, y, w, h
  double score = 1;
};

struct DetectionNoise {
  double jitter = 0.0;          // σ of each box edge, as a fraction of the box's width/height
  double confusion = 0.0;       // probability that a detection carries a wrong catalog id
  int false_positives = 0;      // extra boxes per image
  double min_visib_fract = 0.1; // GT instances less visible than this are not detected
};

// `info` is parallel to `gt`; `catalog_ids` are the ids confusion and false positives draw from.
std::vector<Detection> detections_from_gt(const std::vector<BopGt>& gt, const std::vector<BopGtInfo>& info,
                                          const std::vector<int>& catalog_ids, int width, int height,
                                          const DetectionNoise& noise, Rng& rng);

void write_detections_json(const std::map<int, std::vector<Detection>>& detections, const std::string& path);
// Throws srp::Error naming the file and field.
std::map<int, std::vector<Detection>> read_detections_json(const std::string& path);

}  // namespace srp::sim
