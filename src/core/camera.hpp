// Pinhole camera (OpenCV convention: x right, y down, z forward; integer pixel coordinates at pixel
// centres) and the region-of-interest arithmetic used to render a crop at another resolution.
#pragma once

#include <Eigen/Core>

namespace srp {

struct Camera {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;

  // The camera that sees the crop [x0, x0 + w) x [y0, y0 + h) of this image resampled to
  // out_w x out_h pixels: pixel (i, j) of the result covers the same ray as the crop's sample at
  // its own centre.
  Camera crop(int x0, int y0, int w, int h, int out_w, int out_h) const {
    Camera c;
    const double sx = double(out_w) / w, sy = double(out_h) / h;
    c.fx = fx * sx;
    c.fy = fy * sy;
    // Pixel centre u (full image) maps to (u - x0 + 0.5) * sx - 0.5 in the crop.
    c.cx = (cx - x0 + 0.5) * sx - 0.5;
    c.cy = (cy - y0 + 0.5) * sy - 0.5;
    c.width = out_w;
    c.height = out_h;
    return c;
  }

  // Back-projects pixel (u, v) at depth z (metres along the optical axis).
  Eigen::Vector3d unproject(double u, double v, double z) const {
    return {(u - cx) / fx * z, (v - cy) / fy * z, z};
  }
  Eigen::Vector2d project(const Eigen::Vector3d& p) const {
    return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
  }
};

}  // namespace srp
