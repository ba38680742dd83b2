// Point-to-surface distances over a uniform grid (see surface_distance.hpp).
#include "model/surface_distance.hpp"

#include "core/error.hpp"
#include "core/random.hpp"

#include <algorithm>
#include <cmath>

namespace srp {

namespace {

Eigen::Vector3d vertex(const Mesh& mesh, uint32_t i) { return mesh.vertices[i].cast<double>(); }

// The closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = va + vb + vc;
  if (!(std::fabs(denom) > 0)) return a;  // a degenerate triangle
  return a + ab * (vb / denom) + ac * (vc / denom);
}

}  // namespace

std::vector<Eigen::Vector3d> surface_samples(const Mesh& mesh, int count, uint64_t seed) {
  std::vector<double> cumulative;
  cumulative.reserve(mesh.triangles.size());
  double total = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = vertex(mesh, t[0]), b = vertex(mesh, t[1]), c = vertex(mesh, t[2]);
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative.push_back(total);
  }
  if (!(total > 0)) fail(SRP_E_INVALID_ARG, "mesh: its triangles have no area");
  Rng rng(seed);
  std::vector<Eigen::Vector3d> out;
  out.reserve(size_t(count));
  for (int i = 0; i < count; ++i) {
    const double u = (i + rng.uniform()) / count * total;  // stratified over the area
    const size_t k = size_t(std::lower_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin());
    const auto& t = mesh.triangles[std::min(k, mesh.triangles.size() - 1)];
    double r1 = rng.uniform(), r2 = rng.uniform();
    if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;
    const Eigen::Vector3d a = vertex(mesh, t[0]), b = vertex(mesh, t[1]), c = vertex(mesh, t[2]);
    out.push_back(a + r1 * (b - a) + r2 * (c - a));
  }
  return out;
}

SurfaceDistance::SurfaceDistance(const Mesh& mesh, double cell, int dense_samples)
    : mesh_(mesh), cell_(cell), points_(surface_samples(mesh, dense_samples, 0xD15Eull)) {
  Eigen::Vector3d hi = vertex(mesh, 0);
  lo_ = hi;
  for (uint32_t i = 0; i < mesh.vertices.size(); ++i) lo_ = lo_.cwiseMin(vertex(mesh, i)), hi = hi.cwiseMax(vertex(mesh, i));
  // At most kMaxCellsPerAxis cells along the longest side (memory stays bounded for a large mesh
  // or a tiny tolerance); a larger cell only widens the range where distance() is exact.
  constexpr double kMaxCellsPerAxis = 160;
  cell_ = cell = std::max(cell, (hi - lo_).maxCoeff() / kMaxCellsPerAxis);
  lo_ -= Eigen::Vector3d::Constant(cell);
  for (int k = 0; k < 3; ++k) dims_[k] = std::max(1, int(std::ceil((hi[k] - lo_[k]) / cell)) + 2);
  const size_t cells = size_t(dims_[0]) * size_t(dims_[1]) * size_t(dims_[2]);

  // Both grids by counting sort: a pass counting per cell, prefix sums, a pass filling.
  auto build = [&](Grid& g, size_t n, const auto& for_each_cell) {
    g.start.assign(cells + 1, 0);
    for (size_t i = 0; i < n; ++i) for_each_cell(i, [&](size_t c) { ++g.start[c + 1]; });
    for (size_t c = 1; c <= cells; ++c) g.start[c] += g.start[c - 1];
    g.items.resize(g.start[cells]);
    std::vector<uint32_t> fill(g.start.begin(), g.start.end() - 1);
    for (size_t i = 0; i < n; ++i) for_each_cell(i, [&](size_t c) { g.items[fill[c]++] = uint32_t(i); });
  };
  build(point_grid_, points_.size(), [&](size_t i, const auto& add) { add(index(cell_of(points_[i]))); });
  build(triangle_grid_, mesh.triangles.size(), [&](size_t i, const auto& add) {
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3d a = vertex(mesh, t[0]), b = vertex(mesh, t[1]), c = vertex(mesh, t[2]);
    const Eigen::Vector3i lo = cell_of(a.cwiseMin(b).cwiseMin(c)), hi = cell_of(a.cwiseMax(b).cwiseMax(c));
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) add(index({x, y, z}));
  });
  seen_.assign(mesh.triangles.size(), 0);
}

Eigen::Vector3i SurfaceDistance::cell_of(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  for (int k = 0; k < 3; ++k) c[k] = int(std::clamp(std::floor((p[k] - lo_[k]) / cell_), -8.0, double(dims_[k] + 8)));
  return c;
}

bool SurfaceDistance::inside(const Eigen::Vector3i& c) const {
  return c.x() >= 0 && c.y() >= 0 && c.z() >= 0 && c.x() < dims_[0] && c.y() < dims_[1] && c.z() < dims_[2];
}

size_t SurfaceDistance::index(const Eigen::Vector3i& c) const {
  return (size_t(c.z()) * size_t(dims_[1]) + size_t(c.y())) * size_t(dims_[0]) + size_t(c.x());
}

double SurfaceDistance::nearest_sample(const Eigen::Vector3d& p, Eigen::Vector3d& on_surface) const {
  constexpr int kReach = 2;
  double best = (kReach * cell_) * (kReach * cell_);
  on_surface = p;
  const Eigen::Vector3i c = cell_of(p);
  for (int dz = -kReach; dz <= kReach; ++dz)
    for (int dy = -kReach; dy <= kReach; ++dy)
      for (int dx = -kReach; dx <= kReach; ++dx) {
        const Eigen::Vector3i q = c + Eigen::Vector3i(dx, dy, dz);
        if (!inside(q)) continue;
        const size_t k = index(q);
        for (uint32_t i = point_grid_.start[k]; i < point_grid_.start[k + 1]; ++i) {
          const Eigen::Vector3d& s = points_[point_grid_.items[i]];
          const double d = (s - p).squaredNorm();
          if (d < best) best = d, on_surface = s;
        }
      }
  return std::sqrt(best);
}

double SurfaceDistance::distance(const Eigen::Vector3d& p) const {
  // Every triangle within one cell of p overlaps a cell next to p's (triangles are binned by
  // their bounding boxes), so the 27 cells around it hold the exact answer up to one cell.
  if (++query_ == 0) std::fill(seen_.begin(), seen_.end(), 0), query_ = 1;
  double best = INFINITY;
  const Eigen::Vector3i c = cell_of(p);
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Eigen::Vector3i q = c + Eigen::Vector3i(dx, dy, dz);
        if (!inside(q)) continue;
        const size_t k = index(q);
        for (uint32_t i = triangle_grid_.start[k]; i < triangle_grid_.start[k + 1]; ++i) {
          const uint32_t tri = triangle_grid_.items[i];
          if (seen_[tri] == query_) continue;
          seen_[tri] = query_;
          const auto& t = mesh_.triangles[tri];
          best = std::min(best, (closest_on_triangle(p, vertex(mesh_, t[0]), vertex(mesh_, t[1]), vertex(mesh_, t[2])) - p).norm());
        }
      }
  if (best <= cell_) return best;
  Eigen::Vector3d q;
  return std::max(cell_, nearest_sample(p, q));
}

}  // namespace srp
