// The checkerboard table slab (see table_mesh.hpp).
#include "sim/table_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace srp::sim {

Mesh make_table_mesh(double half_x, double half_y, double thickness, double square) {
  Mesh m;
  auto quad = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& d, std::array<uint8_t, 3> rgb) {
    // a, b, c, d counter-clockwise seen from outside.
    const uint32_t base = uint32_t(m.vertices.size());
    for (const auto* p : {&a, &b, &c, &d}) {
      m.vertices.push_back(p->cast<float>());
      m.colors.push_back(rgb);
    }
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
  };
  const std::array<uint8_t, 3> light{196, 170, 132}, dark{168, 140, 104}, side{120, 100, 80};
  const int nx = std::max(1, int(std::lround(2 * half_x / square)));
  const int ny = std::max(1, int(std::lround(2 * half_y / square)));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double x0 = -half_x + 2 * half_x * i / nx, x1 = -half_x + 2 * half_x * (i + 1) / nx;
      const double y0 = -half_y + 2 * half_y * j / ny, y1 = -half_y + 2 * half_y * (j + 1) / ny;
      quad({x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}, (i + j) % 2 ? dark : light);
    }
  }
  const double zb = -thickness;
  quad({-half_x, -half_y, zb}, {-half_x, half_y, zb}, {half_x, half_y, zb}, {half_x, -half_y, zb}, side);
  quad({-half_x, -half_y, zb}, {half_x, -half_y, zb}, {half_x, -half_y, 0}, {-half_x, -half_y, 0}, side);
  quad({half_x, -half_y, zb}, {half_x, half_y, zb}, {half_x, half_y, 0}, {half_x, -half_y, 0}, side);
  quad({half_x, half_y, zb}, {-half_x, half_y, zb}, {-half_x, half_y, 0}, {half_x, half_y, 0}, side);
  quad({-half_x, half_y, zb}, {-half_x, -half_y, zb}, {-half_x, -half_y, 0}, {-half_x, half_y, 0}, side);
  return m;
}

}  // namespace srp::sim
