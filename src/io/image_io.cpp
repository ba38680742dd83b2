// Depth / colour PNG I/O through OpenCV's imgcodecs, and the label / overlay visualisations.
// OpenCV stores colour as BGR; everything here converts to and from RGB at the boundary so that the
// rest of the library never sees BGR.
#include "io/image_io.hpp"

#include "core/error.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

namespace srp {
namespace {

void require_file(const std::string& path, const char* what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    fail(SRP_E_NOT_FOUND, std::string(what) + " '" + path + "' does not exist");
  if (std::filesystem::is_directory(path, ec))
    fail(SRP_E_IO, std::string(what) + " '" + path + "' is a directory, not an image file");
}

std::string describe(const cv::Mat& m) {
  const char* depth = "unknown-depth";
  switch (m.depth()) {
    case CV_8U: depth = "8-bit"; break;
    case CV_8S: depth = "8-bit signed"; break;
    case CV_16U: depth = "16-bit"; break;
    case CV_16S: depth = "16-bit signed"; break;
    case CV_32S: depth = "32-bit integer"; break;
    case CV_32F: depth = "32-bit float"; break;
    case CV_64F: depth = "64-bit float"; break;
    default: break;
  }
  return std::string(depth) + " " + std::to_string(m.channels()) + "-channel " + std::to_string(m.cols) +
         "x" + std::to_string(m.rows);
}

cv::Mat imread_checked(const std::string& path, const char* what) {
  require_file(path, what);
  cv::Mat m;
  try {
    m = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    fail(SRP_E_FORMAT, std::string(what) + " '" + path + "': OpenCV could not decode it: " + e.what());
  }
  if (m.empty())
    fail(SRP_E_FORMAT, std::string(what) + " '" + path + "': not an image OpenCV can decode (or empty)");
  return m;
}

void imwrite_checked(const std::string& path, const cv::Mat& m, const char* what) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, m);
  } catch (const cv::Exception& e) {
    fail(SRP_E_IO, std::string(what) + " '" + path + "': OpenCV could not write it: " + e.what());
  }
  if (!ok) fail(SRP_E_IO, std::string(what) + " '" + path + "' could not be written");
}

template <class T>
void require_consistent(const Image<T>& img, const char* what) {
  if (img.width <= 0 || img.height <= 0)
    fail(SRP_E_INVALID_ARG, std::string(what) + " has size " + std::to_string(img.width) + "x" +
                                std::to_string(img.height) + " (must be positive)");
  if (img.pixels.size() != size_t(img.width) * size_t(img.height))
    fail(SRP_E_INVALID_ARG, std::string(what) + " holds " + std::to_string(img.pixels.size()) +
                                " pixels, expected " + std::to_string(img.width) + "x" + std::to_string(img.height));
}

void require_scale(double depth_scale_mm) {
  if (!std::isfinite(depth_scale_mm) || depth_scale_mm <= 0)
    fail(SRP_E_INVALID_ARG, "depth_scale_mm is " + std::to_string(depth_scale_mm) + " (must be finite and > 0)");
}

// HSV (h in [0, 1)) to 8-bit RGB.
std::array<uint8_t, 3> hsv_to_rgb(double h, double s, double v) {
  const double h6 = h * 6.0;
  const int sector = int(h6) % 6;
  const double f = h6 - std::floor(h6);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (sector) {
    case 0: r = v; g = t; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
  }
  auto to8 = [](double x) { return uint8_t(std::lround(std::clamp(x, 0.0, 1.0) * 255.0)); };
  return {to8(r), to8(g), to8(b)};
}

// Colours of labels 0..kCached-1, so that the per-pixel loops do no trigonometry or allocation.
constexpr int kCached = 256;
struct LabelPalette {
  std::array<std::array<uint8_t, 3>, kCached> colors;
  LabelPalette() {
    for (int i = 0; i < kCached; ++i) colors[size_t(i)] = label_color(i);
  }
  std::array<uint8_t, 3> operator()(int32_t label) const {
    if (label >= 0 && label < kCached) return colors[size_t(label)];
    return label_color(label);
  }
};

}  // namespace

DepthImage read_depth_png(const std::string& path, double depth_scale_mm) {
  require_scale(depth_scale_mm);
  const cv::Mat m = imread_checked(path, "depth image");
  if (m.type() != CV_16UC1)
    fail(SRP_E_FORMAT, "depth image '" + path + "' is " + describe(m) +
                           "; expected a 16-bit single-channel image");
  DepthImage out(m.cols, m.rows, 0.0f);
  const double to_m = depth_scale_mm / 1000.0;
  for (int y = 0; y < m.rows; ++y) {
    const uint16_t* row = m.ptr<uint16_t>(y);
    float* dst = &out.at(0, y);
    for (int x = 0; x < m.cols; ++x) dst[x] = float(double(row[x]) * to_m);
  }
  return out;
}

void write_depth_png(const DepthImage& depth, const std::string& path, double depth_scale_mm) {
  require_scale(depth_scale_mm);
  require_consistent(depth, "depth image");
  cv::Mat m(depth.height, depth.width, CV_16UC1);
  const double to_units = 1000.0 / depth_scale_mm;
  for (int y = 0; y < depth.height; ++y) {
    const float* src = &depth.at(0, y);
    uint16_t* row = m.ptr<uint16_t>(y);
    for (int x = 0; x < depth.width; ++x) {
      const double z = src[x];
      // NaN, negative and zero depth all mean "no reading" (0); +inf and far values clamp.
      if (!(z > 0)) {
        row[x] = 0;
        continue;
      }
      const double units = std::round(z * to_units);
      row[x] = units >= 65535.0 ? uint16_t(65535) : uint16_t(units);
    }
  }
  imwrite_checked(path, m, "depth image");
}

RgbImage read_rgb_png(const std::string& path) {
  const cv::Mat m = imread_checked(path, "colour image");
  if (m.depth() != CV_8U || (m.channels() != 1 && m.channels() != 3 && m.channels() != 4))
    fail(SRP_E_FORMAT, "colour image '" + path + "' is " + describe(m) +
                           "; expected 8-bit grey, BGR or BGRA");
  RgbImage out(m.cols, m.rows);
  const int c = m.channels();
  for (int y = 0; y < m.rows; ++y) {
    const uint8_t* row = m.ptr<uint8_t>(y);
    auto* dst = &out.at(0, y);
    for (int x = 0; x < m.cols; ++x) {
      const uint8_t* px = row + size_t(x) * size_t(c);
      if (c == 1)
        dst[x] = {px[0], px[0], px[0]};
      else
        dst[x] = {px[2], px[1], px[0]};  // BGR(A) -> RGB, alpha dropped
    }
  }
  return out;
}

void write_rgb_png(const RgbImage& rgb, const std::string& path) {
  require_consistent(rgb, "colour image");
  cv::Mat m(rgb.height, rgb.width, CV_8UC3);
  for (int y = 0; y < rgb.height; ++y) {
    const auto* src = &rgb.at(0, y);
    uint8_t* row = m.ptr<uint8_t>(y);
    for (int x = 0; x < rgb.width; ++x) {
      row[3 * x + 0] = src[x][2];
      row[3 * x + 1] = src[x][1];
      row[3 * x + 2] = src[x][0];
    }
  }
  imwrite_checked(path, m, "colour image");
}

std::array<uint8_t, 3> label_color(int32_t label) {
  if (label < 0) return {0, 0, 0};
  // Golden-ratio hue steps keep consecutive labels far apart on the colour wheel; saturation and
  // value alternate on a slower cycle so that labels whose hues come close again still differ.
  const double golden = 0.6180339887498949;
  const double h = std::fmod(0.05 + double(label) * golden, 1.0);
  static const double kSat[3] = {0.9, 0.55, 0.75};
  static const double kVal[2] = {1.0, 0.75};
  const double s = kSat[(label / 7) % 3];
  const double v = kVal[(label / 3) % 2];
  return hsv_to_rgb(h, s, v);
}

RgbImage colorize_labels(const LabelImage& labels) {
  require_consistent(labels, "label image");
  const LabelPalette palette;
  RgbImage out(labels.width, labels.height);
  for (size_t i = 0; i < labels.pixels.size(); ++i) out.pixels[i] = palette(labels.pixels[i]);
  return out;
}

RgbImage make_overlay(const DepthImage& depth, const LabelImage& labels, const RgbImage* background) {
  require_consistent(depth, "overlay depth");
  const int w = depth.width, h = depth.height;
  const bool have_labels = !labels.empty();
  if (have_labels) {
    require_consistent(labels, "overlay labels");
    if (labels.width != w || labels.height != h)
      fail(SRP_E_INVALID_ARG, "overlay labels are " + std::to_string(labels.width) + "x" +
                                  std::to_string(labels.height) + " but depth is " + std::to_string(w) + "x" +
                                  std::to_string(h));
  }
  if (background) {
    require_consistent(*background, "overlay background");
    if (background->width != w || background->height != h)
      fail(SRP_E_INVALID_ARG, "overlay background is " + std::to_string(background->width) + "x" +
                                  std::to_string(background->height) + " but depth is " + std::to_string(w) +
                                  "x" + std::to_string(h));
  }

  // Shade depth between the nearest and farthest valid readings: near = bright.
  float zmin = std::numeric_limits<float>::infinity(), zmax = 0;
  for (float z : depth.pixels)
    if (z > 0 && std::isfinite(z)) {
      zmin = std::min(zmin, z);
      zmax = std::max(zmax, z);
    }
  const double range = zmax > zmin ? double(zmax - zmin) : 1.0;

  const LabelPalette palette;
  RgbImage out(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float z = depth.at(x, y);
      const bool valid = z > 0 && std::isfinite(z);
      const double shade = valid ? 1.0 - 0.75 * (double(z) - zmin) / range : 0.0;  // 0.25 .. 1
      double rgb[3];
      for (int c = 0; c < 3; ++c) {
        const double grey = 255.0 * shade;
        if (background) {
          const double bg = background->at(x, y)[size_t(c)];
          rgb[c] = valid ? 0.6 * bg + 0.4 * grey : bg;
        } else {
          rgb[c] = valid ? grey : 24.0;  // invalid depth: near-black, distinct from far (0.25)
        }
      }
      if (have_labels) {
        const int32_t l = labels.at(x, y);
        if (l >= 0) {
          const auto col = palette(l);
          // A silhouette edge: any 4-neighbour with another label, or the image border.
          const bool edge = x == 0 || y == 0 || x == w - 1 || y == h - 1 || labels.at(x - 1, y) != l ||
                            labels.at(x + 1, y) != l || labels.at(x, y - 1) != l || labels.at(x, y + 1) != l;
          for (int c = 0; c < 3; ++c)
            rgb[c] = edge ? double(col[size_t(c)]) : 0.75 * rgb[c] + 0.25 * double(col[size_t(c)]);
        }
      }
      auto& dst = out.at(x, y);
      for (int c = 0; c < 3; ++c) dst[size_t(c)] = uint8_t(std::lround(std::clamp(rgb[c], 0.0, 255.0)));
    }
  }
  return out;
}

}  // namespace srp
