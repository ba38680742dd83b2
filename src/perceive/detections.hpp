// Object detections: image boxes with a confidence per class, from any external detector, and the
// detections JSON file the tool reads and writes.
//
// ---- Detections JSON format ---------------------------------------------------------------------
//   {
//     "detections": [
//       {"bbox": [x, y, w, h], "scores": {"6": 0.9, "3": 0.1}},   // confidence per catalog id
//       {"bbox": [x, y, w, h], "label": 6, "score": 0.9}          // or one label and its score
//     ]
//   }
// bbox: pixels, x/y the top-left corner of the box (integer pixel coordinates, column x covers
// [x - 0.5, x + 0.5) as in core/camera.hpp), w, h > 0; numbers may be fractional (they are rounded
// outwards to whole pixels). A scores object needs at least one entry; keys are catalog ids
// (decimal strings). Scores are finite and >= 0 (not necessarily normalised). "score" defaults to
// 1 with "label". Unknown keys are errors except "comment".
// Errors (SRP_E_FORMAT for malformed files, SRP_E_INVALID_ARG / SRP_E_NOT_FOUND from validation)
// name the file and the field: "det.json: detections[2].bbox: box lies outside the 640x480 image".
#pragma once

#include <map>
#include <string>
#include <vector>

namespace srp {

class Catalog;

struct Box {
  int x = 0, y = 0, w = 0, h = 0;  // pixels; [x, x + w) x [y, y + h)
};

// Intersection over union of two boxes (0 when either is empty or they do not overlap).
double box_iou(const Box& a, const Box& b);

struct Detection {
  Box box;
  std::map<int, double> scores;  // catalog object id -> confidence (>= 0)

  // The class with the highest score (ties: the smaller id) and that score.
  int best_label() const;
  double best_score() const;
};

// Parses the JSON text; `what` names its source in messages (a file name).
std::vector<Detection> parse_detections_json(const std::string& text, const std::string& what);
std::vector<Detection> read_detections(const std::string& path);
std::string detections_to_json(const std::vector<Detection>& detections);
void write_detections(const std::vector<Detection>& detections, const std::string& path);

// Checks the detections against an image of width x height and a catalog: a box must be
// non-empty and overlap the image (it is clipped to it in place), every id must be in the catalog
// (SRP_E_NOT_FOUND), every score finite and >= 0 (SRP_E_INVALID_ARG), at least one score each.
// `what` prefixes messages ("detections" or a file name).
void validate_detections(std::vector<Detection>& detections, int width, int height, const Catalog& catalog,
                         const std::string& what = "detections");

}  // namespace srp
