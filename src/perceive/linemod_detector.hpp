// The built-in detector: LINEMOD template matching (OpenCV contrib, cv::linemod; Hinterstoisser et
// al. 2012) with templates rendered from the catalog's meshes, so it needs no training images.
//
// Templates: for every catalog object and every view of linemod_views.hpp, the shaded colour and
// the depth (millimetres) of the object alone are rendered with the detector's camera; LINEMOD's
// ColorGradient and DepthNormal modalities (cv::linemod::getDefaultLINEMOD(): 63 features each,
// two pyramid levels, T = 5 and 8) extract one template, plus the offset of the object's mask box
// from the template's feature box. Views where LINEMOD finds too few features are skipped.
//
// Matching: with a colour image both modalities are matched; without one (frame.color NULL) the
// DepthNormal halves of the same templates are matched alone, leaving out the views where more
// than 60 % of the normal features share one orientation (a flat face filling the view matches
// any plane, the table included). Matches at or above
// `match_threshold` (similarity in percent) become boxes (the template's mask box at the match
// location, clipped to the image). Greedy non-maximum suppression over all classes, most similar
// first: a match whose box overlaps a kept box with IoU >= nms_iou merges into it (its class score
// is the best similarity / 100 of that class among the merged matches), else it starts a new box
// while fewer than max_detections are kept. Deterministic.
//
// Cache: save() writes the templates with cv::FileStorage (YAML; gzip when the name ends in .gz)
// together with two fingerprints: the catalog's (ids, mesh vertices, colours, triangles) and the
// settings' (camera intrinsics, view sampling, LINEMOD parameters). load() rejects a file whose
// fingerprints differ from the given catalog's and settings' with SRP_E_INVALID_ARG naming which
// one, and a file that is not such a cache with SRP_E_FORMAT. It never rebuilds on its own.
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "io/image_io.hpp"
#include "perceive/detections.hpp"
#include "perceive/linemod_views.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace cv::linemod {
class Detector;
}

namespace srp {

class Catalog;

struct LinemodOptions {
  ViewSampling views;            // template settings (in the settings fingerprint)
  double match_threshold = 80;   // percent, (0, 100]
  double nms_iou = 0.5;          // (0, 1]
  int max_detections = 10;       // >= 1
  int threads = 0;               // template building: 0 = all cores
};

// Throws SRP_E_INVALID_ARG naming prefix + the field when an option is out of range.
void check_linemod_options(const LinemodOptions& options, const std::string& prefix = "");

// Hex FNV-1a 64 of the catalog's ids, full-detail meshes (vertices, colours, triangles), in
// catalog order.
std::string catalog_fingerprint(const Catalog& catalog);

class LinemodDetector {
 public:
  // Renders and extracts every template. progress(fraction) returning false cancels
  // (SRP_E_CANCELLED). Throws SRP_E_INVALID_ARG for out-of-range options or an empty catalog.
  static LinemodDetector build(const Catalog& catalog, const Camera& camera, const LinemodOptions& options,
                               const std::function<bool(double)>& progress = {});
  // Reads a cache written by save() (see the top of this file for its checks); the options'
  // matching fields are taken from `options`, not from the file.
  static LinemodDetector load(const std::string& path, const Catalog& catalog, const Camera& camera,
                              const LinemodOptions& options);
  void save(const std::string& path) const;
  // The cache policy of the C API and the tool: load `cache_path` when it exists (errors as load()),
  // else build and save to it (SRP_E_IO when that fails); empty path: build only. *from_cache says
  // which happened.
  static LinemodDetector load_or_build(const std::string& cache_path, const Catalog& catalog, const Camera& camera,
                                       const LinemodOptions& options, const std::function<bool(double)>& progress,
                                       bool* from_cache);

  // Detects the catalog's objects in a depth image (metres, 0 = none) of the detector's camera size
  // and, when `color` is not null, its colour image of the same size.
  std::vector<Detection> detect(const DepthImage& depth, const RgbImage* color) const;

  const Camera& camera() const { return camera_; }
  const std::string& catalog_fingerprint() const { return catalog_fingerprint_; }
  int num_classes() const;
  int num_templates() const;

  LinemodDetector(LinemodDetector&&) noexcept;
  LinemodDetector& operator=(LinemodDetector&&) noexcept;
  ~LinemodDetector();

 private:
  LinemodDetector();
  struct TemplateBox {
    int dx = 0, dy = 0, w = 0, h = 0;  // the mask box relative to the match location
  };
  // Derives the depth-only detector and the frame padding from full_'s templates.
  void finish_templates();

  Camera camera_;
  LinemodOptions options_;
  std::string catalog_fingerprint_, settings_fingerprint_;
  std::unique_ptr<cv::linemod::Detector> full_;        // ColorGradient + DepthNormal
  std::unique_ptr<cv::linemod::Detector> depth_only_;  // DepthNormal halves of the same templates
  std::vector<int> class_ids_;                         // catalog ids, in the detector's class order
  std::vector<std::vector<TemplateBox>> boxes_;        // [class][template id]
  std::vector<std::vector<int>> depth_templates_;      // [class][depth-only id] -> template id
  int min_width_ = 0, min_height_ = 0;                 // frames are padded to at least this
};

}  // namespace srp
