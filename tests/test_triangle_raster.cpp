// The rasterizer's per-triangle kernels against each other: the float kernel (draw_oriented takes
// it whenever setup_float admits the triangle) must cover exactly the pixels of the all-double
// kernel, give the same labels and depths within its stated bound, and never touch rows outside
// its band, for every tile shape (boxes 1, 2, 4, 8 and more pixels wide) and at the image's edges.
#include "render/triangle_raster.hpp"

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using srp::raster::Box;
using srp::raster::FloatBatch;
using srp::raster::Surface;

constexpr int kWidth = 97, kHeight = 83;  // odd sizes: tiles run over the last columns and rows

struct Triangle {
  double u[3], v[3], iz[3];  // positive-area order
};

// The pixel coordinates' 2^-32 px grid (cpu_rasterizer.cpp).
double snap(double x) { return std::rint(x * 0x1p32) * 0x1p-32; }

Box box_of(const Triangle& t, int row_begin, int row_end) {
  const double ulo = std::ceil(std::min({t.u[0], t.u[1], t.u[2]})), uhi = std::floor(std::max({t.u[0], t.u[1], t.u[2]}));
  const double vlo = std::ceil(std::min({t.v[0], t.v[1], t.v[2]})), vhi = std::floor(std::max({t.v[0], t.v[1], t.v[2]}));
  return {std::max(ulo, 0.0), std::min(uhi, double(kWidth - 1)), std::max(vlo, double(row_begin)),
          std::min(vhi, double(row_end - 1))};
}

// Whether setup_float admits the triangle (draw_oriented's one-lane batch).
bool takes_float_kernel(const Triangle& t) {
  FloatBatch f;
  return srp::raster::setup_float(srp::raster::one_triangle_batch(t.u, t.v, t.iz), 1, f) == 1;
}

// Puts the triangle in positive-area order; returns its area (times 2).
double orient(Triangle& t) {
  const double area = (t.u[1] - t.u[0]) * (t.v[2] - t.v[0]) - (t.v[1] - t.v[0]) * (t.u[2] - t.u[0]);
  if (area < 0) {
    std::swap(t.u[1], t.u[2]);
    std::swap(t.v[1], t.v[2]);
    std::swap(t.iz[1], t.iz[2]);
  }
  return std::abs(area);
}

// Random triangles whose boxes are `w_lo`..`w_hi` pixels wide and up to `h_hi` high, anywhere over
// the image and past its edges, with depths in [0.5, 1.5] m (some spanning too much for floats).
std::vector<Triangle> random_triangles(std::mt19937& rng, int count, double w_lo, double w_hi, double h_hi) {
  std::uniform_real_distribution<double> any(0, 1);
  std::vector<Triangle> out;
  while (int(out.size()) < count) {
    Triangle t;
    const double cu = -4 + any(rng) * (kWidth + 8), cv = -4 + any(rng) * (kHeight + 8);
    const double w = w_lo + any(rng) * (w_hi - w_lo), h = 0.5 + any(rng) * h_hi;
    const double z0 = 0.5 + any(rng);
    const double dz = any(rng) < 0.8 ? 0.02 : 0.5;  // most triangles nearly fronto-parallel
    for (int k = 0; k < 3; ++k) {
      t.u[k] = snap(cu + (any(rng) - 0.5) * w);
      t.v[k] = snap(cv + (any(rng) - 0.5) * h);
      t.iz[k] = 1.0 / (z0 + (any(rng) - 0.5) * dz);
    }
    if (orient(t) > 0) out.push_back(t);
  }
  return out;
}

// Triangles with an edge through a row of pixel centres, offset by 2^-26 px or not at all: the
// float edge values there are within their error bound of zero, so only the double test can
// decide those pixels (exactly on the edge: the top-left rule).
std::vector<Triangle> near_edge_triangles(std::mt19937& rng, int count) {
  std::uniform_int_distribution<int> cell(2, 90), step(-6, 6), off(-1, 1);
  std::uniform_real_distribution<double> any(0, 1);
  std::vector<Triangle> out;
  while (int(out.size()) < count) {
    Triangle t;
    const int x0 = cell(rng), y0 = cell(rng) % 78, mx = step(rng), my = step(rng);
    const double d = off(rng) * 0x1p-26;
    t.u[0] = x0 + d, t.v[0] = y0 - d;
    t.u[1] = x0 + 3 * mx + d, t.v[1] = y0 + 3 * my - d;  // the edge passes (x0 + k mx, y0 + k my)
    t.u[2] = snap(x0 + 1.5 * mx + (any(rng) - 0.5) * 9), t.v[2] = snap(y0 + 1.5 * my + (any(rng) - 0.5) * 9);
    for (int k = 0; k < 3; ++k) t.iz[k] = 1.0 / (0.8 + 0.01 * k);
    if (orient(t) >= 1) out.push_back(t);
  }
  return out;
}

struct Result {
  int drawn = 0, float_triangles = 0, covered = 0;
  double max_rel_dz = 0;
};

// Draws each triangle alone with both kernels over the band [row_begin, row_end) and compares.
Result compare_kernels(const std::vector<Triangle>& tris, int row_begin, int row_end) {
  Result r;
  const size_t n = size_t(kWidth) * kHeight;
  std::vector<float> da(n), db(n);
  std::vector<int32_t> la(n), lb(n);
  for (size_t i = 0; i < tris.size(); ++i) {
    const Triangle& t = tris[i];
    const Box box = box_of(t, row_begin, row_end);
    if (box.empty()) continue;
    ++r.drawn;
    // Rows outside the band hold a sentinel that neither kernel may touch.
    for (size_t p = 0; p < n; ++p) {
      const int y = int(p / kWidth);
      const bool band = y >= row_begin && y < row_end;
      da[p] = db[p] = band ? 0.f : -7.f;
      la[p] = lb[p] = band ? -1 : -7;
    }
    srp::raster::draw_exact(Surface{da.data(), la.data(), kWidth, row_end}, t.u, t.v, t.iz, box, 5);
    srp::raster::draw_oriented(Surface{db.data(), lb.data(), kWidth, row_end}, t.u, t.v, t.iz, box, 5);
    r.float_triangles += takes_float_kernel(t);
    for (size_t p = 0; p < n; ++p) {
      const int x = int(p % kWidth), y = int(p / kWidth);
      if (y < row_begin || y >= row_end) {
        EXPECT_EQ(db[p], -7.f) << "triangle " << i << " wrote row " << y << " outside its band";
        EXPECT_EQ(lb[p], -7) << "triangle " << i << " row " << y;
        continue;
      }
      EXPECT_EQ(da[p] > 0, db[p] > 0) << "triangle " << i << " pixel " << x << "," << y;
      EXPECT_EQ(la[p], lb[p]) << "triangle " << i << " pixel " << x << "," << y;
      if (da[p] > 0 && db[p] > 0) {
        ++r.covered;
        r.max_rel_dz = std::max(r.max_rel_dz, std::abs(double(db[p]) - da[p]) / da[p]);
      }
      if (::testing::Test::HasFailure()) return r;
    }
  }
  return r;
}

TEST(TriangleRaster, FloatKernelCoversExactlyTheDoubleKernelsPixelsForEveryTileShape) {
  std::mt19937 rng(2026);
  // Box widths 1, 2, 3-4, 5-8 (one tile shape each), and wide boxes (rows narrowed), tall ones.
  const struct {
    double w_lo, w_hi, h_hi;
    const char* name;
  } kinds[] = {{0.2, 1.8, 30, "1 px wide"}, {1.2, 2.8, 30, "2 px wide"}, {2.2, 4.8, 20, "4 px wide"},
               {4.2, 8.8, 12, "8 px wide"}, {8, 70, 40, "wide"}, {0.5, 12, 3, "flat"}};
  for (const auto& k : kinds) {
    const std::vector<Triangle> tris = random_triangles(rng, 300, k.w_lo, k.w_hi, k.h_hi);
    const Result r = compare_kernels(tris, 0, kHeight);
    std::printf("%-10s %d of %d triangles in the float kernel, %d pixels, max |dz| / z %.3g\n", k.name,
                r.float_triangles, r.drawn, r.covered, r.max_rel_dz);
    EXPECT_GT(5 * r.float_triangles, 4 * r.drawn) << k.name;  // the rest are slivers and steep ones
    EXPECT_GT(r.covered, 200) << k.name;
    EXPECT_LT(r.max_rel_dz, 0x1p-16) << k.name;  // the setup's 2^-17 bound plus float rounding
    if (::testing::Test::HasFailure()) return;
  }
  const std::vector<Triangle> tris = near_edge_triangles(rng, 600);
  const Result r = compare_kernels(tris, 0, kHeight);
  std::printf("near edge  %d of %d triangles in the float kernel, %d pixels\n", r.float_triangles, r.drawn, r.covered);
  EXPECT_GT(5 * r.float_triangles, 4 * r.drawn);
}

// Rows outside a band belong to another thread: the kernels may neither read nor write them. The
// band's buffer has rows of one page each, and the pages of the rows outside the band are made
// inaccessible, so that any access there faults.
TEST(TriangleRaster, KernelsNeverTouchRowsOutsideTheirBand) {
  const size_t page = size_t(sysconf(_SC_PAGESIZE));
  const int width = int(page / sizeof(float)), rows = 64;
  void* mem = mmap(nullptr, page * rows * 2, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(mem, MAP_FAILED);
  float* depth = static_cast<float*>(mem);
  int32_t* labels = reinterpret_cast<int32_t*>(static_cast<char*>(mem) + page * rows);
  std::mt19937 rng(7);
  const std::vector<Triangle> tris = random_triangles(rng, 400, 0.5, 12, 30);
  std::vector<float> want(size_t(width) * rows);
  std::vector<int32_t> want_labels(want.size());
  // Bands ending a few rows after a tile start, where whole-tile accesses would run past them.
  for (const int row_end : {13, 41, 42, 43}) {
    const int row_begin = row_end - 13;
    ASSERT_EQ(mprotect(mem, page * rows * 2, PROT_READ | PROT_WRITE), 0);
    std::fill(depth, depth + size_t(width) * rows, 0.f);
    std::fill(labels, labels + size_t(width) * rows, -1);
    std::fill(want.begin(), want.end(), 0.f);
    std::fill(want_labels.begin(), want_labels.end(), -1);
    for (int y = 0; y < rows; ++y)
      if (y < row_begin || y >= row_end) {
        ASSERT_EQ(mprotect(depth + size_t(y) * width, page, PROT_NONE), 0);
        ASSERT_EQ(mprotect(labels + size_t(y) * width, page, PROT_NONE), 0);
      }
    int drawn = 0, fast = 0;
    for (const Triangle& t : tris) {
      const Box box = box_of(t, row_begin, row_end);
      if (box.empty()) continue;
      ++drawn;
      fast += takes_float_kernel(t);
      srp::raster::draw_oriented(Surface{depth, labels, width, row_end}, t.u, t.v, t.iz, box, 3);
      srp::raster::draw_exact(Surface{want.data(), want_labels.data(), width, row_end}, t.u, t.v, t.iz, box, 3);
    }
    std::printf("band [%d, %d): %d of %d triangles in the float kernel\n", row_begin, row_end, fast, drawn);
    EXPECT_GT(5 * fast, 4 * drawn);
    for (int y = row_begin; y < row_end; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const size_t p = size_t(y) * width + x;
        ASSERT_EQ(depth[p] > 0, want[p] > 0) << x << "," << y;
        ASSERT_EQ(labels[p], want_labels[p]) << x << "," << y;
      }
  }
  munmap(mem, page * rows * 2);
}

}  // namespace
