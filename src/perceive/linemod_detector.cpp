// The LINEMOD detector: template building, matching, cache (see linemod_detector.hpp).
#include "perceive/linemod_detector.hpp"

#include "core/error.hpp"
#include "core/thread_pool.hpp"
#include "model/catalog.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/rgbd/linemod.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <tuple>

namespace srp {

namespace {

constexpr int kCacheVersion = 1;
constexpr int kMinMaskPixels = 64;  // smaller views give no usable template
constexpr double kMaxOneNormalFraction = 0.6;  // depth-only matching: see finish_templates

struct Fnv {
  uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof v);
  }
  std::string hex() const {
    char s[17];
    std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(h));
    return s;
  }
};

cv::Ptr<cv::linemod::Detector> make_cv_detector() { return cv::linemod::getDefaultLINEMOD(); }

std::string settings_fingerprint(const Camera& c, const ViewSampling& v) {
  Fnv f;
  f.value(kCacheVersion);
  for (double x : {c.fx, c.fy, c.cx, c.cy, v.min_distance, v.max_distance}) f.value(x);
  for (int x : {c.width, c.height, v.view_points, v.in_plane_steps, v.num_distances}) f.value(x);
  // The LINEMOD parameters as OpenCV writes them (modalities, thresholds, T per level).
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  make_cv_detector()->write(fs);
  const std::string params = fs.releaseAndGetString();
  f.bytes(params.data(), params.size());
  return f.hex();
}

// Padding that makes every pyramid level's size a multiple of its sampling step T (cv::linemod's
// linearisation needs it) and of 16: OpenCV 4.6's orUnaligned8u decides once per call whether its
// rows are 16-byte aligned, so a level whose width is not a multiple of 16 bytes crashes it
// (SIGSEGV in Detector::match; opencv_contrib PR 4192). 640 x 480 needs no padding.
int size_step(const cv::linemod::Detector& d) {
  int step = 1;
  for (int l = 0; l < d.pyramidLevels(); ++l) step = std::lcm(step, std::lcm(d.getT(l), 16) << l);
  return step;
}

int modality_index(const cv::linemod::Detector& d, const char* name) {
  const auto& m = d.getModalities();
  for (size_t i = 0; i < m.size(); ++i)
    if (m[i]->name() == name) return int(i);
  fail(SRP_E_INTERNAL, std::string("LINEMOD detector has no ") + name + " modality");
}

}  // namespace

void check_linemod_options(const LinemodOptions& o, const std::string& prefix) {
  const ViewSampling& v = o.views;
  auto bad = [&](const std::string& m) { fail(SRP_E_INVALID_ARG, prefix + m); };
  if (v.view_points < 1 || v.view_points > 10000) bad("view_points " + std::to_string(v.view_points) + " is outside 1..10000");
  if (v.in_plane_steps < 1 || v.in_plane_steps > 360)
    bad("in_plane_steps " + std::to_string(v.in_plane_steps) + " is outside 1..360");
  if (v.num_distances < 1 || v.num_distances > 32) bad("num_distances " + std::to_string(v.num_distances) + " is outside 1..32");
  if (!std::isfinite(v.min_distance) || !std::isfinite(v.max_distance) || v.min_distance < 0.05 ||
      v.max_distance < v.min_distance || v.max_distance > 20)
    bad("min_distance, max_distance [" + std::to_string(v.min_distance) + ", " + std::to_string(v.max_distance) +
        "] m must satisfy 0.05 <= min_distance <= max_distance <= 20");
  if (int64_t(v.view_points) * v.in_plane_steps * v.num_distances > 100000)
    bad("view_points * in_plane_steps * num_distances is over 100000 templates per object");
  if (!(o.match_threshold > 0 && o.match_threshold <= 100))
    bad("match_threshold " + std::to_string(o.match_threshold) + " is outside (0, 100]");
  if (!(o.nms_iou > 0 && o.nms_iou <= 1)) bad("nms_iou " + std::to_string(o.nms_iou) + " is outside (0, 1]");
  if (o.max_detections < 1 || o.max_detections > 10000)
    bad("max_detections " + std::to_string(o.max_detections) + " is outside 1..10000");
  if (o.threads < 0 || o.threads > 1024) bad("threads " + std::to_string(o.threads) + " is outside 0..1024");
}

std::string catalog_fingerprint(const Catalog& catalog) {
  Fnv f;
  f.value(uint64_t(catalog.objects.size()));
  for (const ObjectModel& o : catalog.objects) {
    f.value(o.id);
    const Mesh& m = o.mesh;
    f.value(uint64_t(m.vertices.size()));
    for (const auto& v : m.vertices) f.bytes(v.data(), 3 * sizeof(float));
    f.value(uint64_t(m.colors.size()));
    if (!m.colors.empty()) f.bytes(m.colors.data(), m.colors.size() * 3);
    f.value(uint64_t(m.triangles.size()));
    if (!m.triangles.empty()) f.bytes(m.triangles.data(), m.triangles.size() * sizeof(m.triangles[0]));
  }
  return f.hex();
}

LinemodDetector::LinemodDetector() = default;
LinemodDetector::LinemodDetector(LinemodDetector&&) noexcept = default;
LinemodDetector& LinemodDetector::operator=(LinemodDetector&&) noexcept = default;
LinemodDetector::~LinemodDetector() = default;

int LinemodDetector::num_classes() const { return int(class_ids_.size()); }
int LinemodDetector::num_templates() const { return full_ ? full_->numTemplates() : 0; }

LinemodDetector LinemodDetector::build(const Catalog& catalog, const Camera& camera, const LinemodOptions& options,
                                       const std::function<bool(double)>& progress) {
  check_linemod_options(options);
  if (catalog.objects.empty()) fail(SRP_E_INVALID_ARG, "catalog: it has no objects");
  const std::vector<View> views = sample_views(options.views);
  struct ObjectTemplates {
    std::vector<std::vector<cv::linemod::Template>> pyramids;
    std::vector<TemplateBox> boxes;
  };
  std::vector<ObjectTemplates> per_object(catalog.objects.size());
  const size_t total = catalog.objects.size() * views.size();
  std::atomic<size_t> done{0};
  std::atomic<bool> cancelled{false};
  ThreadPool pool(options.threads);
  pool.parallel_for(catalog.objects.size(), 1, [&](size_t begin, size_t end, int slot) {
    for (size_t i = begin; i < end; ++i) {
      const ObjectModel& object = catalog.objects[i];
      const std::string cls = std::to_string(object.id);
      const cv::Ptr<cv::linemod::Detector> one = make_cv_detector();
      for (const View& view : views) {
        if (cancelled) return;
        const RenderedView rv = render_view(object, camera, view);
        ++done;
        if (slot == 0 && progress && !progress(double(done) / double(total))) cancelled = true;
        if (rv.mask_pixels < kMinMaskPixels) continue;
        const cv::Mat color(rv.height, rv.width, CV_8UC3, const_cast<std::array<uint8_t, 3>*>(rv.color.data()));
        const cv::Mat depth(rv.height, rv.width, CV_16U, const_cast<uint16_t*>(rv.depth_mm.data()));
        const cv::Mat mask(rv.height, rv.width, CV_8U, const_cast<uint8_t*>(rv.mask.data()));
        cv::Rect features_box;
        const int id = one->addTemplate({color, depth}, cls, mask, &features_box);
        if (id < 0) continue;
        per_object[i].pyramids.push_back(one->getTemplates(cls, id));
        per_object[i].boxes.push_back(
            {rv.box_x - features_box.x, rv.box_y - features_box.y, rv.box_w, rv.box_h});
      }
    }
  });
  if (cancelled) fail(SRP_E_CANCELLED, "template building was cancelled");

  LinemodDetector d;
  d.camera_ = camera;
  d.options_ = options;
  d.catalog_fingerprint_ = srp::catalog_fingerprint(catalog);
  d.settings_fingerprint_ = settings_fingerprint(camera, options.views);
  d.full_ = std::make_unique<cv::linemod::Detector>(*make_cv_detector());
  for (size_t i = 0; i < catalog.objects.size(); ++i) {
    if (per_object[i].pyramids.empty()) continue;  // too small at every view: never detected
    const std::string cls = std::to_string(catalog.objects[i].id);
    for (const auto& pyramid : per_object[i].pyramids) d.full_->addSyntheticTemplate(pyramid, cls);
    d.class_ids_.push_back(catalog.objects[i].id);
    d.boxes_.push_back(std::move(per_object[i].boxes));
  }
  d.finish_templates();
  return d;
}

void LinemodDetector::finish_templates() {
  const int normals = modality_index(*full_, "DepthNormal");
  const int mods = int(full_->getModalities().size());
  std::vector<int> t;
  for (int l = 0; l < full_->pyramidLevels(); ++l) t.push_back(full_->getT(l));
  depth_only_ = std::make_unique<cv::linemod::Detector>(
      std::vector<cv::Ptr<cv::linemod::Modality>>{full_->getModalities()[size_t(normals)]}, t);
  depth_templates_.assign(class_ids_.size(), {});
  // cv::linemod refines a match at level l over a window 16 T_l wide around it and reads outside
  // the image when the image is not at least that much larger than the template: frames are padded
  // (right and bottom) to this size.
  min_width_ = min_height_ = 0;
  for (int c : class_ids_)
    for (int id = 0; id < full_->numTemplates(std::to_string(c)); ++id)
      for (const cv::linemod::Template& templ : full_->getTemplates(std::to_string(c), id)) {
        const int margin = 16 * full_->getT(templ.pyramid_level) + 2;
        min_width_ = std::max(min_width_, (templ.width + margin) << templ.pyramid_level);
        min_height_ = std::max(min_height_, (templ.height + margin) << templ.pyramid_level);
      }
  for (size_t c = 0; c < class_ids_.size(); ++c) {
    const std::string name = std::to_string(class_ids_[c]);
    for (int id = 0; id < full_->numTemplates(name); ++id) {
      const auto& pyramid = full_->getTemplates(name, id);
      // A view filled by one flat face has (nearly) one normal orientation and matches any plane,
      // the table included: without colour to tell them apart such templates are left out.
      int histogram[8] = {0};
      const auto& features = pyramid[size_t(normals)].features;
      for (const cv::linemod::Feature& f : features) ++histogram[f.label & 7];
      if (*std::max_element(histogram, histogram + 8) > kMaxOneNormalFraction * double(features.size())) continue;
      std::vector<cv::linemod::Template> depth_pyramid;
      for (int l = 0; l < full_->pyramidLevels(); ++l) depth_pyramid.push_back(pyramid[size_t(l * mods + normals)]);
      depth_only_->addSyntheticTemplate(depth_pyramid, name);
      depth_templates_[c].push_back(id);
    }
  }
}

std::vector<Detection> LinemodDetector::detect(const DepthImage& depth, const RgbImage* color) const {
  if (depth.width != camera_.width || depth.height != camera_.height)
    fail(SRP_E_INVALID_ARG, "depth is " + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                                " but the detector's templates were made for " + std::to_string(camera_.width) + "x" +
                                std::to_string(camera_.height));
  if (color && (color->width != depth.width || color->height != depth.height))
    fail(SRP_E_INVALID_ARG, "color is not the depth image's size");
  const cv::linemod::Detector& det = color ? *full_ : *depth_only_;
  const int step = size_step(det);
  const int pw = (std::max(depth.width, min_width_) + step - 1) / step * step;
  const int ph = (std::max(depth.height, min_height_) + step - 1) / step * step;
  cv::Mat depth_mm(ph, pw, CV_16U, cv::Scalar(0));
  for (int y = 0; y < depth.height; ++y) {
    auto* row = depth_mm.ptr<uint16_t>(y);
    for (int x = 0; x < depth.width; ++x) {
      const float z = depth.at(x, y);
      row[x] = z > 0 ? uint16_t(std::min(65535L, std::lround(z * 1000.0))) : 0;
    }
  }
  std::vector<cv::Mat> sources;
  if (color) {
    const cv::Mat rgb(color->height, color->width, CV_8UC3, const_cast<std::array<uint8_t, 3>*>(color->data()));
    cv::Mat padded;
    cv::copyMakeBorder(rgb, padded, 0, ph - depth.height, 0, pw - depth.width, cv::BORDER_REPLICATE);
    sources.push_back(padded);
  }
  sources.push_back(depth_mm);
  std::vector<cv::linemod::Match> matches;
  if (det.numTemplates() > 0) det.match(sources, float(options_.match_threshold), matches);

  std::map<std::string, size_t> class_index;
  for (size_t i = 0; i < class_ids_.size(); ++i) class_index[std::to_string(class_ids_[i])] = i;
  struct Hit {
    Box box;
    int id;
    double similarity;
    int template_id;
  };
  std::vector<Hit> hits;
  for (const cv::linemod::Match& m : matches) {
    const auto it = class_index.find(m.class_id);
    if (it == class_index.end()) continue;
    const int full_id = color ? m.template_id : depth_templates_[it->second][size_t(m.template_id)];
    const TemplateBox& b = boxes_[it->second][size_t(full_id)];
    const int x0 = std::max(0, m.x + b.dx), y0 = std::max(0, m.y + b.dy);
    const int x1 = std::min(depth.width, m.x + b.dx + b.w), y1 = std::min(depth.height, m.y + b.dy + b.h);
    if (x1 <= x0 || y1 <= y0) continue;
    hits.push_back({{x0, y0, x1 - x0, y1 - y0}, class_ids_[it->second], double(m.similarity), full_id});
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
    if (a.similarity != b.similarity) return a.similarity > b.similarity;
    if (a.id != b.id) return a.id < b.id;
    if (a.template_id != b.template_id) return a.template_id < b.template_id;
    return std::tie(a.box.x, a.box.y) < std::tie(b.box.x, b.box.y);
  });
  std::vector<Detection> out;
  for (const Hit& h : hits) {
    Detection* merged = nullptr;
    for (Detection& d : out)
      if (box_iou(d.box, h.box) >= options_.nms_iou) {
        merged = &d;
        break;
      }
    const double score = h.similarity / 100.0;
    if (merged) {
      double& s = merged->scores[h.id];
      s = std::max(s, score);
    } else if (int(out.size()) < options_.max_detections) {
      Detection d;
      d.box = h.box;
      d.scores[h.id] = score;
      out.push_back(std::move(d));
    }
  }
  return out;
}

// ---- Cache ----------------------------------------------------------------------------------
// Layout: srp_linemod_version, catalog_fingerprint, settings_fingerprint, detector (OpenCV's
// Detector::write: pyramid levels, T, modalities), classes: per class catalog_id, headers
// (per template and pyramid entry: template id, width, height, pyramid level, feature count;
// CV_32S), features (x, y, label; CV_16S) and boxes (dx, dy, w, h per template; CV_32S).

void LinemodDetector::save(const std::string& path) const {
  // Probed first: cv::FileStorage would log its failure to stderr (the library never prints).
  if (!std::ofstream(path, std::ios::binary)) fail(SRP_E_IO, "cache " + path + ": cannot be written");
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::WRITE | cv::FileStorage::BASE64))
      fail(SRP_E_IO, "cache " + path + ": cannot be written");
    fs << "srp_linemod_version" << kCacheVersion;
    fs << "catalog_fingerprint" << catalog_fingerprint_;
    fs << "settings_fingerprint" << settings_fingerprint_;
    fs << "detector" << "{";
    full_->write(fs);
    fs << "}";
    fs << "classes" << "[";
    for (size_t c = 0; c < class_ids_.size(); ++c) {
      const std::string name = std::to_string(class_ids_[c]);
      std::vector<int32_t> headers;
      std::vector<int16_t> features;
      for (int id = 0; id < full_->numTemplates(name); ++id)
        for (const cv::linemod::Template& t : full_->getTemplates(name, id)) {
          headers.insert(headers.end(), {id, t.width, t.height, t.pyramid_level, int32_t(t.features.size())});
          for (const cv::linemod::Feature& f : t.features)
            features.insert(features.end(), {int16_t(f.x), int16_t(f.y), int16_t(f.label)});
        }
      std::vector<int32_t> boxes;
      for (const TemplateBox& b : boxes_[c]) boxes.insert(boxes.end(), {b.dx, b.dy, b.w, b.h});
      fs << "{" << "catalog_id" << class_ids_[c];
      fs << "headers" << cv::Mat(int(headers.size() / 5), 5, CV_32S, headers.data());
      fs << "features" << cv::Mat(int(features.size() / 3), 3, CV_16S, features.data());
      fs << "boxes" << cv::Mat(int(boxes.size() / 4), 4, CV_32S, boxes.data());
      fs << "}";
    }
    fs << "]";
    fs.release();
  } catch (const cv::Exception& e) {
    std::remove(path.c_str());  // no half-written cache for the next load to trip over
    fail(SRP_E_IO, "cache " + path + ": writing it failed (" + e.what() + ")");
  }
}

LinemodDetector LinemodDetector::load(const std::string& path, const Catalog& catalog, const Camera& camera,
                                      const LinemodOptions& options) {
  check_linemod_options(options);
  LinemodDetector d;
  d.camera_ = camera;
  d.options_ = options;
  d.catalog_fingerprint_ = srp::catalog_fingerprint(catalog);
  d.settings_fingerprint_ = settings_fingerprint(camera, options.views);
  auto bad = [&](const std::string& why) { fail(SRP_E_FORMAT, "cache " + path + ": not a LINEMOD template cache (" + why + ")"); };
  try {
    if (!std::ifstream(path, std::ios::binary)) fail(SRP_E_NOT_FOUND, "cache " + path + ": cannot be read");
    cv::FileStorage fs;
    if (!fs.open(path, cv::FileStorage::READ)) fail(SRP_E_NOT_FOUND, "cache " + path + ": cannot be read");
    if (fs["srp_linemod_version"].empty() || int(fs["srp_linemod_version"]) != kCacheVersion)
      bad("no srp_linemod_version " + std::to_string(kCacheVersion));
    if (!fs["catalog_fingerprint"].isString() || !fs["settings_fingerprint"].isString()) bad("no fingerprints");
    const std::string cat = fs["catalog_fingerprint"], settings = fs["settings_fingerprint"];
    if (cat != d.catalog_fingerprint_)
      fail(SRP_E_INVALID_ARG, "cache " + path + ": its templates were built for another catalog (fingerprint " + cat + ", this catalog's is " +
                                  d.catalog_fingerprint_ + "); build them again or use another cache file");
    if (settings != d.settings_fingerprint_)
      fail(SRP_E_INVALID_ARG, "cache " + path + ": its templates were built with another camera or view sampling (settings fingerprint " +
                                  settings + ", expected " + d.settings_fingerprint_ + ")");
    d.full_ = std::make_unique<cv::linemod::Detector>();
    d.full_->read(fs["detector"]);
    const int levels = d.full_->pyramidLevels(), mods = int(d.full_->getModalities().size());
    if (levels < 1 || levels > 4 || mods != 2 || d.full_->getModalities()[0]->name() != "ColorGradient" ||
        d.full_->getModalities()[1]->name() != "DepthNormal")
      bad("detector parameters");
    for (int l = 0; l < levels; ++l)
      if (d.full_->getT(l) < 1 || d.full_->getT(l) > 16) bad("detector parameters");
    const cv::FileNode classes = fs["classes"];
    if (!classes.isSeq()) bad("no classes");
    for (const cv::FileNode& c : classes) {
      const int id = c["catalog_id"];
      if (!catalog.find(id)) bad("class " + std::to_string(id) + " is not in the catalog");
      if (std::find(d.class_ids_.begin(), d.class_ids_.end(), id) != d.class_ids_.end())
        bad("class " + std::to_string(id) + " appears twice");
      cv::Mat headers, features, boxes;
      c["headers"] >> headers;
      c["features"] >> features;
      c["boxes"] >> boxes;
      if (headers.type() != CV_32S || headers.cols != 5 || features.type() != CV_16S || features.cols != 3 ||
          boxes.type() != CV_32S || boxes.cols != 4 || headers.rows != boxes.rows * levels * mods)
        bad("class " + std::to_string(id) + ": table shapes");
      const std::string name = std::to_string(id);
      std::vector<TemplateBox> class_boxes;
      int next_feature = 0;
      for (int t = 0; t < boxes.rows; ++t) {
        std::vector<cv::linemod::Template> pyramid(size_t(levels * mods));
        for (int e = 0; e < levels * mods; ++e) {
          const int* h = headers.ptr<int32_t>(t * levels * mods + e);
          cv::linemod::Template& templ = pyramid[size_t(e)];
          templ.width = h[1], templ.height = h[2], templ.pyramid_level = h[3];
          if (h[0] != t || h[1] < 0 || h[2] < 0 || h[1] > 8192 || h[2] > 8192 || h[3] != e / mods || h[4] < 1 ||
              h[4] > features.rows - next_feature)
            bad("class " + std::to_string(id) + " template " + std::to_string(t) + ": header");
          for (int k = 0; k < h[4]; ++k) {
            const int16_t* f = features.ptr<int16_t>(next_feature++);
            // OpenCV's own templates put features on [0, width] x [0, height] (inclusive).
            if (f[0] < 0 || f[1] < 0 || f[0] > h[1] || f[1] > h[2] || f[2] < 0 || f[2] > 7)
              bad("class " + std::to_string(id) + " template " + std::to_string(t) + ": feature");
            templ.features.emplace_back(f[0], f[1], f[2]);
          }
        }
        d.full_->addSyntheticTemplate(pyramid, name);
        const int* b = boxes.ptr<int32_t>(t);
        if (b[2] < 1 || b[3] < 1) bad("class " + std::to_string(id) + " template " + std::to_string(t) + ": box");
        class_boxes.push_back({b[0], b[1], b[2], b[3]});
      }
      if (next_feature != features.rows) bad("class " + std::to_string(id) + ": extra features");
      d.class_ids_.push_back(id);
      d.boxes_.push_back(std::move(class_boxes));
    }
  } catch (const cv::Exception& e) {
    bad(e.what());
  }
  d.finish_templates();
  return d;
}

LinemodDetector LinemodDetector::load_or_build(const std::string& cache_path, const Catalog& catalog,
                                               const Camera& camera, const LinemodOptions& options,
                                               const std::function<bool(double)>& progress, bool* from_cache) {
  const bool cached = !cache_path.empty() && std::filesystem::exists(cache_path);
  if (from_cache) *from_cache = cached;
  if (cached) return load(cache_path, catalog, camera, options);
  LinemodDetector d = build(catalog, camera, options, progress);
  if (!cache_path.empty()) d.save(cache_path);
  return d;
}

}  // namespace srp
