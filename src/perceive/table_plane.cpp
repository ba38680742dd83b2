// RANSAC table plane (see table_plane.hpp).
#include "perceive/table_plane.hpp"

#include "core/error.hpp"
#include "core/random.hpp"

#include <Eigen/Eigenvalues>
#include <string>
#include <vector>

namespace srp {

TablePlane fit_table_plane(const DepthImage& depth, const Camera& camera, const TablePlaneOptions& options) {
  if (depth.width != camera.width || depth.height != camera.height)
    fail(SRP_E_INVALID_ARG, "depth: " + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                                " does not match the camera's " + std::to_string(camera.width) + "x" +
                                std::to_string(camera.height));
  const int stride = std::max(1, options.stride);
  std::vector<Eigen::Vector3d> pts;
  size_t sampled = 0;  // every sampled pixel, with depth or not: the table must fill part of the view
  for (int y = stride / 2; y < depth.height; y += stride)
    for (int x = stride / 2; x < depth.width; x += stride) {
      ++sampled;
      const float z = depth.at(x, y);
      if (z > 0 && std::isfinite(z)) pts.push_back(camera.unproject(x, y, z));
    }
  if (pts.size() < 3) fail(SRP_E_NO_SOLUTION, "depth: too few valid pixels to fit a table plane");
  Rng rng(mix_seed(options.seed, 0x7AB1E));
  const size_t n = pts.size();
  Eigen::Vector3d best_n(0, 0, -1);
  double best_d = 0;
  size_t best_count = 0;
  for (int it = 0; it < options.iterations; ++it) {
    const Eigen::Vector3d& a = pts[rng.below(n)];
    const Eigen::Vector3d& b = pts[rng.below(n)];
    const Eigen::Vector3d& c = pts[rng.below(n)];
    Eigen::Vector3d nrm = (b - a).cross(c - a);
    const double len = nrm.norm();
    if (len < 1e-9) continue;
    nrm /= len;
    const double d = -nrm.dot(a);
    size_t count = 0;
    for (const auto& p : pts) count += std::abs(nrm.dot(p) + d) < options.inlier_distance;
    if (count > best_count) {
      best_count = count;
      best_n = nrm;
      best_d = d;
    }
  }
  // Relative to the whole image, not to the valid points: otherwise the largest face of a lone
  // object in an otherwise empty frame passes for the table.
  if (best_count < 3 || double(best_count) < options.min_inlier_fraction * double(sampled))
    fail(SRP_E_NO_SOLUTION, "depth: no plane covers " + std::to_string(int(options.min_inlier_fraction * 100)) +
                                " % of the image (no table in view?)");
  // Least-squares refit on the inliers: the normal is the smallest principal axis.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::vector<const Eigen::Vector3d*> inl;
  for (const auto& p : pts)
    if (std::abs(best_n.dot(p) + best_d) < options.inlier_distance) inl.push_back(&p);
  for (const auto* p : inl) centroid += *p;
  centroid /= double(inl.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto* p : inl) cov += (*p - centroid) * (*p - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Vector3d z = es.eigenvectors().col(0).normalized();
  if (z.dot(-centroid) < 0) z = -z;  // towards the camera (at the origin)
  // x: the camera's x axis projected on the plane (any fixed choice would do; this one is stable).
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z * z.x();
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - z * z.y();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  TablePlane out;
  out.camera_from_table.linear().col(0) = x;
  out.camera_from_table.linear().col(1) = y;
  out.camera_from_table.linear().col(2) = z;
  out.camera_from_table.translation() = centroid;
  size_t count = 0;
  for (const auto& p : pts) count += std::abs(z.dot(p - centroid)) < options.inlier_distance;
  out.inlier_fraction = double(count) / double(n);
  return out;
}

}  // namespace srp
