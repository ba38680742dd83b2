// The CPU depth rasterizer (see cpu_rasterizer.hpp and the contract in renderer.hpp).
//
// Exactness is designed in, because the OSMesa agreement test, the ROI-vs-full comparisons and the
// thread-count invariance all compare bytes or sub-millimetre depths:
//  - Pixel coordinates of vertices are doubles on a 2^-32 px grid (the principal point is snapped to
//    the same grid). Differences of two such numbers of magnitude < 2^21 px are exact, so every edge
//    function input (pixel centre minus vertex, vertex minus vertex) is exact and independent of any
//    origin: a crop at scale 1 (cx - x0), a row band or another bounding box gives the same bits.
//  - Edge functions are evaluated directly per pixel (no incremental stepping, whose rounding would
//    depend on where a row starts), each from the lexicographically smaller endpoint of its edge, so
//    the two triangles sharing an edge compute exactly negated values: with the top-left rule every
//    pixel centre on a shared edge belongs to exactly one of them (no cracks, no double hits).
//  - Depth is perspective-correct: 1/z is interpolated linearly in screen space with the unnormalised
//    barycentrics (the edge functions) normalised by their own sum at that pixel, which keeps the
//    error at float rounding of the result even for slivers (DEPENDENCIES.md: absolute-coordinate
//    plane equations gave millimetre noise, integer snapping 7 mm). The float kernel evaluates the
//    edge functions in float from the box's first pixel (a function of the triangle alone) and
//    admits only triangles whose depth error that bounds below 2^-17 of the depth.
// Speed: per-triangle setup dominates (most triangles cover 0-6 px), so vertices are transformed and
// projected once per item into scratch (AVX2), then two passes run over the triangles:
//  1. cull_triangles, eight at a time in float: a conservative filter (never a decision, see its
//     comment) that drops the clear back faces and the boxes without a pixel centre, about 80 % of
//     a typical render's triangles, and packs the rest into a survivor list in mesh order;
//  2. draw_triangles, four survivors at a time in double: the exact facing and box tests, then the
//     kernels of triangle_raster.cpp: unclamped boxes of <= 8 pixels four at a time, one per lane,
//     in double; larger ones set up four at a time and drawn one by one by the float kernel, in
//     tiles of 8 pixels shaped to the box (1x8 to 8x1: the tall, narrow boxes of cylinder sides
//     take 2-8 rows per step), with the pixels near an edge decided in double so that coverage
//     stays exact.
// Vertex data is fetched with plain loads, not vgather, which is slower on the AMD EPYC cores this
// runs on. What each of these steps is worth: docs/benchmarks.md, "Rendering".
#include "render/cpu_rasterizer.hpp"

#include "render/triangle_raster.hpp"

#include "core/error.hpp"
#include "core/thread_pool.hpp"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace srp {

struct Rasterizer::Target {
  float fx, fy;     // focal lengths (float: vertices are projected in float)
  double cxq, cyq;  // principal point snapped to the 2^-32 px grid
  int width, height, row_begin, row_end;
  float* depth;
  int32_t* labels;  // may be null: depth only
};

namespace {

using raster::Box;

constexpr double kGrid = 0x1p32;
constexpr double kInvGrid = 0x1p-32;
// Rounds a pixel offset to the 2^-32 px grid (a no-op for floats of magnitude >= 2^-9).
inline double snap(double x) { return std::rint(x * kGrid) * kInvGrid; }

// Pixel-range helpers that turn NaN into "empty" (every comparison with NaN is false).
inline double clamp_lo(double x, double lo) { return x > lo ? x : (x == x ? lo : x); }
inline double clamp_hi(double x, double hi) { return x < hi ? x : (x == x ? hi : x); }

// base[idx[0..3]] with plain loads (faster than vgatherdpd on the machines measured).
inline __m256d load4(const double* base, const int32_t* idx) {
  return _mm256_setr_pd(base[idx[0]], base[idx[1]], base[idx[2]], base[idx[3]]);
}

inline Box pixel_box(double umin, double umax, double vmin, double vmax, int width, int row_begin, int row_end) {
  return {clamp_lo(std::ceil(umin), 0.0), clamp_hi(std::floor(umax), double(width - 1)),
          clamp_lo(std::ceil(vmin), double(row_begin)), clamp_hi(std::floor(vmax), double(row_end - 1))};
}

// Scalar entry for one projected triangle in mesh order (used by the clipping path): culls back
// faces (non-negative area in image coordinates, whose v axis points down) and empty boxes.
void fill_triangle(int width, int row_begin, int row_end, float* depth, int32_t* labels, const double* u,
                   const double* v, const double* iz, int32_t label) {
  const double area = (u[1] - u[0]) * (v[2] - v[0]) - (v[1] - v[0]) * (u[2] - u[0]);
  if (!(area < 0)) return;  // back face, edge-on or NaN
  const Box box = pixel_box(std::min(u[0], std::min(u[1], u[2])), std::max(u[0], std::max(u[1], u[2])),
                            std::min(v[0], std::min(v[1], v[2])), std::max(v[0], std::max(v[1], v[2])),
                            width, row_begin, row_end);
  if (box.empty()) return;
  const double ou[3] = {u[0], u[2], u[1]}, ov[3] = {v[0], v[2], v[1]}, oiz[3] = {iz[0], iz[2], iz[1]};
  raster::draw_oriented({depth, labels, width, row_end}, ou, ov, oiz, box, label);
}

}  // namespace

void Rasterizer::project_vertices(const Target& t, const RenderItem& item) {
  const Mesh& mesh = *item.mesh;
  const size_t n = mesh.vertices.size();
  if (u_.size() < n) {
    cx_.resize(n);
    cy_.resize(n);
    cz_.resize(n);
    uvf_.resize(2 * n);
    u_.resize(n);
    v_.resize(n);
    iz_.resize(n);
  }
  const Eigen::Matrix3f r = item.camera_from_object.linear();
  const Eigen::Vector3f p = item.camera_from_object.translation();
  const float r00 = r(0, 0), r01 = r(0, 1), r02 = r(0, 2), r10 = r(1, 0), r11 = r(1, 1), r12 = r(1, 2),
              r20 = r(2, 0), r21 = r(2, 1), r22 = r(2, 2), p0 = p.x(), p1 = p.y(), p2 = p.z();
  const float near = DepthRenderer::near_plane, fx = t.fx, fy = t.fy;
  const double cxq = t.cxq, cyq = t.cyq;
  const float* src = mesh.vertices.data()->data();  // Vector3f: 3 packed floats
  float* ox = cx_.data();
  float* oy = cy_.data();
  float* oz = cz_.data();
  for (size_t i = 0; i < n; ++i) {
    const float x = src[3 * i], y = src[3 * i + 1], z = src[3 * i + 2];
    ox[i] = r00 * x + r01 * y + r02 * z + p0;
    oy[i] = r10 * x + r11 * y + r12 * z + p1;
    oz[i] = r20 * x + r21 * y + r22 * z + p2;
  }
  // Projection, four vertices at a time; the tail goes through the same instructions via a padded
  // copy so that a vertex's bits never depend on the mesh size. A vertex nearer than the near plane
  // gets u = NaN: the batch culling then sends each of its triangles to the clipping path, which
  // only uses camera-frame coordinates for it.
  const __m128 nearv = _mm_set1_ps(near), fxv = _mm_set1_ps(fx), fyv = _mm_set1_ps(fy), onef = _mm_set1_ps(1.0f);
  const __m256d grid = _mm256_set1_pd(kGrid), inv_grid = _mm256_set1_pd(kInvGrid);
  const __m256d cxv = _mm256_set1_pd(cxq), cyv = _mm256_set1_pd(cyq), oned = _mm256_set1_pd(1.0);
  const __m256d nan = _mm256_set1_pd(std::numeric_limits<double>::quiet_NaN());
  const auto project4 = [&](const float* X4, const float* Y4, const float* Z4, double* u4, double* v4, double* iz4,
                            float* uv8) {
    const __m128 X = _mm_loadu_ps(X4), Y = _mm_loadu_ps(Y4), Z = _mm_loadu_ps(Z4);
    const __m128 zc = _mm_max_ps(Z, nearv);  // a NaN Z gives near (finite, unused: clipped below)
    const __m128 inv = _mm_div_ps(onef, zc);
    const __m256d a = _mm256_cvtps_pd(_mm_mul_ps(_mm_mul_ps(fxv, X), inv));
    const __m256d b = _mm256_cvtps_pd(_mm_mul_ps(_mm_mul_ps(fyv, Y), inv));
    const int rnd = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
    const __m256d u = _mm256_add_pd(_mm256_mul_pd(_mm256_round_pd(_mm256_mul_pd(a, grid), rnd), inv_grid), cxv);
    const __m256d v = _mm256_add_pd(_mm256_mul_pd(_mm256_round_pd(_mm256_mul_pd(b, grid), rnd), inv_grid), cyv);
    // Z < near or NaN: clipped.
    const __m256d clip = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm_castps_si128(_mm_cmpnge_ps(Z, nearv))));
    const __m256d uc = _mm256_blendv_pd(u, nan, clip);
    _mm256_storeu_pd(u4, uc);
    _mm256_storeu_pd(v4, v);
    // The culling pass's copy, (u, v) pairs rounded to float: a monotone map (see cull_triangles).
    const __m128 uf = _mm256_cvtpd_ps(uc), vf = _mm256_cvtpd_ps(v);
    _mm_storeu_ps(uv8, _mm_unpacklo_ps(uf, vf));
    _mm_storeu_ps(uv8 + 4, _mm_unpackhi_ps(uf, vf));
    _mm256_storeu_pd(iz4, _mm256_div_pd(oned, _mm256_cvtps_pd(zc)));
  };
  size_t i = 0;
  for (; i + 4 <= n; i += 4)
    project4(ox + i, oy + i, oz + i, u_.data() + i, v_.data() + i, iz_.data() + i, uvf_.data() + 2 * i);
  if (i < n) {
    float X4[4] = {0, 0, 0, 0}, Y4[4] = {0, 0, 0, 0}, Z4[4] = {1, 1, 1, 1};
    double u4[4], v4[4], iz4[4];
    float uv8[8];
    for (size_t k = i; k < n; ++k) X4[k - i] = ox[k], Y4[k - i] = oy[k], Z4[k - i] = oz[k];
    project4(X4, Y4, Z4, u4, v4, iz4, uv8);
    for (size_t k = i; k < n; ++k) {
      u_[k] = u4[k - i], v_[k] = v4[k - i], iz_[k] = iz4[k - i];
      uvf_[2 * k] = uv8[2 * (k - i)], uvf_[2 * k + 1] = uv8[2 * (k - i) + 1];
    }
  }
}

// A triangle with a vertex nearer than the near plane: Sutherland-Hodgman against z = near in the
// camera frame, then a fan of at most two triangles. Intersections are computed from the endpoint
// with the smaller vertex index so that neighbouring triangles get the same new vertex.
void Rasterizer::draw_clipped(const Target& t, const uint32_t idx[3], int32_t label) const {
  const double near = DepthRenderer::near_plane;
  double pu[4], pv[4], piz[4];
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const uint32_t a = idx[k], b = idx[(k + 1) % 3];
    const bool a_in = cz_[a] >= float(near), b_in = cz_[b] >= float(near);
    if (a_in) {
      pu[n] = u_[a];
      pv[n] = v_[a];
      piz[n] = iz_[a];
      ++n;
    }
    if (a_in != b_in) {
      const uint32_t p = std::min(a, b), q = std::max(a, b);
      const double s = (near - cz_[p]) / (double(cz_[q]) - cz_[p]);
      const double X = cx_[p] + s * (double(cx_[q]) - cx_[p]);
      const double Y = cy_[p] + s * (double(cy_[q]) - cy_[p]);
      pu[n] = snap(double(t.fx) * X / near) + t.cxq;
      pv[n] = snap(double(t.fy) * Y / near) + t.cyq;
      piz[n] = 1.0 / near;
      ++n;
    }
  }
  for (int k = 1; k + 1 < n; ++k) {
    const double u3[3] = {pu[0], pu[k], pu[k + 1]};
    const double v3[3] = {pv[0], pv[k], pv[k + 1]};
    const double iz3[3] = {piz[0], piz[k], piz[k + 1]};
    fill_triangle(t.width, t.row_begin, t.row_end, t.depth, t.labels, u3, v3, iz3, label);
  }
}

namespace {

// Left-packing of 8 lanes: for a lane mask, the indices of its set lanes in order, a nibble each
// (AVX2 has no compress-store; this plus vpermd is its usual stand-in).
struct PackTable {
  uint32_t v[256];
  constexpr PackTable() : v() {
    for (int m = 0; m < 256; ++m) {
      uint32_t p = 0;
      int n = 0;
      for (int k = 0; k < 8; ++k)
        if (m >> k & 1) p |= uint32_t(k) << (4 * n++);
      v[m] = p;
    }
  }
};
constexpr PackTable kPack;

inline __m256i pack_permutation(int mask) {
  const __m256i shifts = _mm256_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28);
  return _mm256_and_si256(_mm256_srlv_epi32(_mm256_set1_epi32(int(kPack.v[mask])), shifts), _mm256_set1_epi32(15));
}

// The vertex indices of 8 packed triangles (24 uint32 at p) as three vectors, one per corner:
// corner c of triangle k sits at 3k + c, and for each corner the 8 positions fall in 8 distinct
// lanes of the three loads, so two blends and one permutation gather them.
inline void load_triangles8(const int32_t* p, __m256i& i0, __m256i& i1, __m256i& i2) {
  const __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
  const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 8));
  const __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 16));
  // Corner 0 = positions 0,3,..,21: a0 a3 a6 | b1 b4 b7 | c2 c5.
  const __m256i x0 = _mm256_blend_epi32(_mm256_blend_epi32(a, b, 0x92), c, 0x24);
  // Corner 1 = 1,4,..,22: a1 a4 a7 | b2 b5 | c0 c3 c6.
  const __m256i x1 = _mm256_blend_epi32(_mm256_blend_epi32(a, b, 0x24), c, 0x49);
  // Corner 2 = 2,5,..,23: a2 a5 | b0 b3 b6 | c1 c4 c7.
  const __m256i x2 = _mm256_blend_epi32(_mm256_blend_epi32(a, b, 0x49), c, 0x92);
  i0 = _mm256_permutevar8x32_epi32(x0, _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5));
  i1 = _mm256_permutevar8x32_epi32(x1, _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6));
  i2 = _mm256_permutevar8x32_epi32(x2, _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7));
}

// Corner c of 8 packed triangles at p: the float (u, v) pairs of their vertices, as u and v
// vectors. Plain 64-bit loads beat vgatherdpd here (bench_render at 160x120);
// loading triangles (0, 1, 4, 5) and (2, 3, 6, 7) makes the in-lane shuffles return natural order.
inline void load_uv8(const double* uv, const int32_t* p, int c, __m256& u, __m256& v) {
  const auto at = [&](int k) { return uv[p[3 * k + c]]; };
  const __m256 lo = _mm256_castpd_ps(_mm256_setr_pd(at(0), at(1), at(4), at(5)));
  const __m256 hi = _mm256_castpd_ps(_mm256_setr_pd(at(2), at(3), at(6), at(7)));
  u = _mm256_shuffle_ps(lo, hi, _MM_SHUFFLE(2, 0, 2, 0));
  v = _mm256_shuffle_ps(lo, hi, _MM_SHUFFLE(3, 1, 3, 1));
}

}  // namespace

// The culling pass: eight triangles at a time in float, keeping (in mesh order) every triangle
// that may be a front face with a pixel centre in its box or that needs clipping. It is a
// conservative filter in front of the exact double tests of draw_triangles, never a decision:
//  - Box: uf = float(u) is rounding to nearest, which is monotone and exact on the integers of
//    the image, so every pixel centre inside the exact box is inside the float box too.
//  - Facing: the float area differs from the double one by at most ~2^-20 M E + 2^-43 M^2 (M the
//    largest |u|, |v|, E the box extent: vertex rounding 2^-24 M, differences, two products and a
//    subtraction); only triangles whose float area exceeds 2^-18 M E + 2^-36 M^2 are dropped as
//    back faces, so the double area of each is positive.
//  - A NaN area marks a vertex behind the near plane (u = NaN): kept for the clipping path.
// Most triangles of a render are back faces or miss every pixel centre, so this pass decides most
// of them at a quarter of the exact pass's cost per triangle.
size_t Rasterizer::cull_triangles(const Target& t, const RenderItem& item) {
  const Mesh& mesh = *item.mesh;
  const size_t n = mesh.triangles.size();
  if (s0_.size() < n + 8) {  // 8 lanes of slack for the packed stores and the exact pass's tail
    s0_.resize(n + 8);
    s1_.resize(n + 8);
    s2_.resize(n + 8);
  }
  const int32_t* tri = reinterpret_cast<const int32_t*>(mesh.triangles.data());  // 3 packed uint32
  const double* uv = reinterpret_cast<const double*>(uvf_.data());  // loaded as 64-bit (u, v) pairs
  int32_t* s0 = s0_.data();
  int32_t* s1 = s1_.data();
  int32_t* s2 = s2_.data();
  const __m256 xmin = _mm256_setzero_ps(), xmax = _mm256_set1_ps(float(t.width - 1));
  const __m256 ymin = _mm256_set1_ps(float(t.row_begin)), ymax = _mm256_set1_ps(float(t.row_end - 1));
  const __m256 tol_me = _mm256_set1_ps(0x1p-18f), tol_mm = _mm256_set1_ps(0x1p-36f);
  const __m256 sign = _mm256_set1_ps(-0.0f);
  size_t kept = 0;
  int32_t tail[24];
  for (size_t first = 0; first < n; first += 8) {
    const size_t count = std::min<size_t>(8, n - first);
    const int32_t* p = tri + 3 * first;
    if (count < 8) {  // the tail: repeat the last triangle in the unused lanes (masked out below)
      for (size_t k = 0; k < 8; ++k)
        for (int c = 0; c < 3; ++c) tail[3 * k + c] = tri[3 * (first + std::min(k, count - 1)) + c];
      p = tail;
    }
    __m256i i0, i1, i2;
    load_triangles8(p, i0, i1, i2);
    __m256 u0, u1, u2, v0, v1, v2;
    load_uv8(uv, p, 0, u0, v0);
    load_uv8(uv, p, 1, u1, v1);
    load_uv8(uv, p, 2, u2, v2);
    const __m256 umin = _mm256_min_ps(u0, _mm256_min_ps(u1, u2)), umax = _mm256_max_ps(u0, _mm256_max_ps(u1, u2));
    const __m256 vmin = _mm256_min_ps(v0, _mm256_min_ps(v1, v2)), vmax = _mm256_max_ps(v0, _mm256_max_ps(v1, v2));
    const __m256 xlo = _mm256_max_ps(_mm256_ceil_ps(umin), xmin), xhi = _mm256_min_ps(_mm256_floor_ps(umax), xmax);
    const __m256 ylo = _mm256_max_ps(_mm256_ceil_ps(vmin), ymin), yhi = _mm256_min_ps(_mm256_floor_ps(vmax), ymax);
    const __m256 has_px = _mm256_and_ps(_mm256_cmp_ps(xlo, xhi, _CMP_LE_OQ), _mm256_cmp_ps(ylo, yhi, _CMP_LE_OQ));
    const __m256 area = _mm256_fmsub_ps(_mm256_sub_ps(u1, u0), _mm256_sub_ps(v2, v0),
                                        _mm256_mul_ps(_mm256_sub_ps(v1, v0), _mm256_sub_ps(u2, u0)));
    const __m256 m = _mm256_max_ps(_mm256_max_ps(umax, _mm256_xor_ps(umin, sign)),
                                   _mm256_max_ps(vmax, _mm256_xor_ps(vmin, sign)));
    const __m256 e = _mm256_max_ps(_mm256_sub_ps(umax, umin), _mm256_sub_ps(vmax, vmin));
    const __m256 tol = _mm256_mul_ps(m, _mm256_fmadd_ps(tol_me, e, _mm256_mul_ps(tol_mm, m)));
    const __m256 back = _mm256_cmp_ps(area, tol, _CMP_GT_OQ);
    const __m256 clip = _mm256_cmp_ps(area, area, _CMP_UNORD_Q);
    const __m256 keep = _mm256_or_ps(clip, _mm256_andnot_ps(back, has_px));
    // Stored unconditionally (branch-free: whether a batch keeps anything is unpredictable).
    const int mask = _mm256_movemask_ps(keep) & ((1 << count) - 1);
    const __m256i perm = pack_permutation(mask);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(s0 + kept), _mm256_permutevar8x32_epi32(i0, perm));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(s1 + kept), _mm256_permutevar8x32_epi32(i1, perm));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(s2 + kept), _mm256_permutevar8x32_epi32(i2, perm));
    kept += size_t(__builtin_popcount(unsigned(mask)));
  }
  // The exact pass's tail: repeat the last survivor in its unused lanes (masked out there; the
  // arrays have slack). Done here so that draw_triangles only reads the scratch.
  for (size_t k = kept; kept > 0 && k % 4 != 0; ++k) {
    s0_[k] = s0_[kept - 1];
    s1_[k] = s1_[kept - 1];
    s2_[k] = s2_[kept - 1];
  }
  return kept;
}

// The exact pass over the culling pass's survivors, four at a time (double lanes, so that the
// decisions are the exact ones): test facing and box emptiness, then set up and rasterise. Within
// one item the drawing order does not matter (every triangle carries the item's label and equal
// depths tie to the same bytes), so the survivors' grouping, which depends on the band, cannot
// change the result.
void Rasterizer::draw_triangles(const Target& t, const RenderItem& item, size_t n) const {
  const double* u = u_.data();
  const double* v = v_.data();
  const double* iz = iz_.data();
  const int32_t* s0 = s0_.data();
  const int32_t* s1 = s1_.data();
  const int32_t* s2 = s2_.data();
  const __m256d xmin = _mm256_setzero_pd(), xmax = _mm256_set1_pd(double(t.width - 1));
  const __m256d ymin = _mm256_set1_pd(double(t.row_begin)), ymax = _mm256_set1_pd(double(t.row_end - 1));
  alignas(32) double bx[4][4];  // xlo, xhi, ylo, yhi per lane
  const raster::Surface out{t.depth, t.labels, t.width, t.row_end};
  for (size_t first = 0; first < n; first += 4) {
    const size_t count = std::min<size_t>(4, n - first);
    const int32_t *j0 = s0 + first, *j1 = s1 + first, *j2 = s2 + first;
    const __m256d u0 = load4(u, j0), u1 = load4(u, j1), u2 = load4(u, j2);
    const __m256d v0 = load4(v, j0), v1 = load4(v, j1), v2 = load4(v, j2);
    const __m256d area = _mm256_sub_pd(_mm256_mul_pd(_mm256_sub_pd(u1, u0), _mm256_sub_pd(v2, v0)),
                                       _mm256_mul_pd(_mm256_sub_pd(v1, v0), _mm256_sub_pd(u2, u0)));
    const __m256d front = _mm256_cmp_pd(area, _mm256_setzero_pd(), _CMP_LT_OQ);
    const int clip_bits = _mm256_movemask_pd(_mm256_cmp_pd(area, area, _CMP_UNORD_Q));  // u = NaN
    // min/max return their second operand when one is NaN; NaN lanes are never front anyway.
    const __m256d uxlo = _mm256_ceil_pd(_mm256_min_pd(u0, _mm256_min_pd(u1, u2)));
    const __m256d uxhi = _mm256_floor_pd(_mm256_max_pd(u0, _mm256_max_pd(u1, u2)));
    const __m256d uylo = _mm256_ceil_pd(_mm256_min_pd(v0, _mm256_min_pd(v1, v2)));
    const __m256d uyhi = _mm256_floor_pd(_mm256_max_pd(v0, _mm256_max_pd(v1, v2)));
    const __m256d xlo = _mm256_max_pd(uxlo, xmin), xhi = _mm256_min_pd(uxhi, xmax);
    const __m256d ylo = _mm256_max_pd(uylo, ymin), yhi = _mm256_min_pd(uyhi, ymax);
    const __m256d has_px = _mm256_and_pd(_mm256_cmp_pd(xlo, xhi, _CMP_LE_OQ), _mm256_cmp_pd(ylo, yhi, _CMP_LE_OQ));
    const int valid = (1 << count) - 1;
    int draw_bits = _mm256_movemask_pd(_mm256_and_pd(front, has_px)) & valid;
    int clipped = clip_bits & valid;
    if ((draw_bits | clipped) == 0) continue;
    const __m256d one = _mm256_set1_pd(1.0);
    // The kernel is chosen on the unclamped box, so that it does not depend on the crop or band.
    const __m256d box_px = _mm256_mul_pd(_mm256_add_pd(_mm256_sub_pd(uxhi, uxlo), one),
                                         _mm256_add_pd(_mm256_sub_pd(uyhi, uylo), one));
    const int small =
        draw_bits & _mm256_movemask_pd(_mm256_cmp_pd(box_px, _mm256_set1_pd(raster::kSmallBox), _CMP_LE_OQ));
    raster::Batch bt;
    bt.u0 = u0, bt.u1 = u1, bt.u2 = u2, bt.v0 = v0, bt.v1 = v1, bt.v2 = v2;
    bt.iz0 = load4(iz, j0), bt.iz1 = load4(iz, j1), bt.iz2 = load4(iz, j2);
    bt.xlo = xlo, bt.xhi = xhi, bt.ylo = ylo, bt.yhi = yhi;
    bt.uxlo = uxlo, bt.uxhi = uxhi, bt.uylo = uylo, bt.uyhi = uyhi;
    if (small) {
      raster::draw_small(out, bt, small, item.label);
      draw_bits &= ~small;
    }
    if (draw_bits) {
      raster::FloatBatch fb;
      const int fast = raster::setup_float(bt, draw_bits, fb);
      _mm256_store_pd(bx[0], xlo);
      _mm256_store_pd(bx[1], xhi);
      _mm256_store_pd(bx[2], ylo);
      _mm256_store_pd(bx[3], yhi);
      while (draw_bits) {
        const int k = __builtin_ctz(unsigned(draw_bits));
        draw_bits &= draw_bits - 1;
        // Positive-area order (0, 2, 1), see fill_triangle.
        const uint32_t a = uint32_t(j0[k]), b = uint32_t(j2[k]), c = uint32_t(j1[k]);
        const double ou[3] = {u[a], u[b], u[c]}, ov[3] = {v[a], v[b], v[c]};
        const Box box{bx[0][k], bx[1][k], bx[2][k], bx[3][k]};
        if (fast >> k & 1) {
          raster::draw_float(out, fb, k, ou, ov, box, item.label);
        } else {
          const double oiz[3] = {iz[a], iz[b], iz[c]};
          raster::draw_exact(out, ou, ov, oiz, box, item.label);
        }
      }
    }
    while (clipped) {
      const int k = __builtin_ctz(unsigned(clipped));
      clipped &= clipped - 1;
      const uint32_t tri_idx[3] = {uint32_t(j0[k]), uint32_t(j1[k]), uint32_t(j2[k])};
      draw_clipped(t, tri_idx, item.label);
    }
  }
}

Rasterizer::Target Rasterizer::make_target(const Camera& camera, const RenderItem* items, size_t count,
                                           float* depth, int32_t* labels, int row_begin, int row_end) {
  if (!items) fail(SRP_E_INVALID_ARG, "Rasterizer::rasterize: items is null");
  if (!depth) fail(SRP_E_INVALID_ARG, "Rasterizer::rasterize: depth buffer is null");
  if (camera.width <= 0 || camera.height <= 0)
    fail(SRP_E_INVALID_ARG, "Rasterizer::rasterize: camera.width/height must be positive, got " +
                                std::to_string(camera.width) + "x" + std::to_string(camera.height));
  if (!(camera.fx > 0 && camera.fy > 0 && std::isfinite(camera.fx) && std::isfinite(camera.fy) &&
        std::isfinite(camera.cx) && std::isfinite(camera.cy)))
    fail(SRP_E_INVALID_ARG, "Rasterizer::rasterize: camera.fx/fy must be finite and positive, cx/cy finite");
  if (row_begin < 0 || row_end > camera.height || row_begin > row_end)
    fail(SRP_E_INVALID_ARG, "Rasterizer::rasterize: rows [" + std::to_string(row_begin) + ", " +
                                std::to_string(row_end) + ") outside the image height " +
                                std::to_string(camera.height));
  for (size_t i = 0; i < count; ++i)
    if (!items[i].mesh)
      fail(SRP_E_INVALID_ARG, "Rasterizer::rasterize: items[" + std::to_string(i) + "].mesh is null");
  Target t;
  t.fx = float(camera.fx);
  t.fy = float(camera.fy);
  t.cxq = snap(camera.cx);
  t.cyq = snap(camera.cy);
  t.width = camera.width;
  t.height = camera.height;
  t.row_begin = row_begin;
  t.row_end = row_end;
  t.depth = depth;
  t.labels = labels;
  return t;
}

size_t Rasterizer::prepare(const Target& t, const RenderItem& item) {
  if (item.mesh->triangles.empty()) return 0;
  project_vertices(t, item);
  return cull_triangles(t, item);
}

void Rasterizer::rasterize(const Camera& camera, const RenderItem* items, size_t count, float* depth,
                           int32_t* labels, int row_begin, int row_end) {
  if (count == 0) return;
  const Target t = make_target(camera, items, count, depth, labels, row_begin, row_end);
  if (row_begin == row_end) return;
  for (size_t i = 0; i < count; ++i) {
    const size_t survivors = prepare(t, items[i]);
    if (survivors > 0) draw_triangles(t, items[i], survivors);
  }
}

CpuRenderer::CpuRenderer(int threads) : pool_(std::make_unique<ThreadPool>(threads)), rasterizers_(1) {}

CpuRenderer::~CpuRenderer() = default;

// When to wake the pool. Bands split the per-pixel work, but each band re-runs the exact pass's
// tests over every survivor of the culling, and waking a worker costs ~10 us on a quiet machine,
// far more on a busy one. So only images of at least kParallelMinPixels whose survivors are few
// next to their pixels (<= 1 per kParallelPixelsPerSurvivor) are banded: on 2 cores, banding
// slows every render below 640x480 and, at 640x480, every mesh with many survivors
// (bench_render, 2 threads against 1; docs/benchmarks.md, "Rendering").
constexpr int64_t kParallelMinPixels = 150000;
constexpr int64_t kParallelPixelsPerSurvivor = 64;

void CpuRenderer::render(const Camera& camera, const RenderItem* items, size_t count, float* depth,
                         int32_t* labels) {
  if (count == 0) return;
  const int threads = pool_->size();
  if (threads == 1 || camera.height < 2 || int64_t(camera.width) * int64_t(camera.height) < kParallelMinPixels) {
    rasterizers_[0].rasterize(camera, items, count, depth, labels);
    return;
  }
  // Project and cull every item once, on this thread, over the whole image (one Rasterizer's
  // scratch per item); the row bands, one per thread (two per thread measured slower), then run
  // only the exact pass over the shared survivors, each clipping the boxes to its rows. Per-pixel
  // results and the set of triangles drawn in a row do not depend on the band (and the order within
  // an item does not matter, see draw_triangles), so any thread count gives the same bytes.
  const Rasterizer::Target full = Rasterizer::make_target(camera, items, count, depth, labels, 0, camera.height);
  if (rasterizers_.size() < count) rasterizers_.resize(count);
  survivors_.resize(count);
  size_t total = 0;
  for (size_t i = 0; i < count; ++i) total += survivors_[i] = rasterizers_[i].prepare(full, items[i]);
  if (total == 0) return;
  if (int64_t(total) * kParallelPixelsPerSurvivor > int64_t(camera.width) * int64_t(camera.height)) {
    for (size_t i = 0; i < count; ++i)  // what rasterize() would do, without preparing again
      if (survivors_[i] > 0) rasterizers_[i].draw_triangles(full, items[i], survivors_[i]);
    return;
  }
  struct Job {
    const Rasterizer::Target* full;
    const RenderItem* items;
    size_t count;
    const std::vector<Rasterizer>* rasterizers;
    const std::vector<size_t>* survivors;
    int bands;
  } job{&full, items, count, &rasterizers_, &survivors_, std::min(camera.height, threads)};
  const Job* jp = &job;  // one pointer keeps the std::function in its small buffer (no allocation)
  pool_->parallel_for(size_t(job.bands), 1, [jp](size_t begin, size_t end, int) {
    for (size_t b = begin; b < end; ++b) {
      Rasterizer::Target band = *jp->full;
      band.row_begin = int(int64_t(band.height) * int64_t(b) / jp->bands);
      band.row_end = int(int64_t(band.height) * int64_t(b + 1) / jp->bands);
      if (band.row_begin == band.row_end) continue;
      for (size_t i = 0; i < jp->count; ++i)
        if ((*jp->survivors)[i] > 0)
          (*jp->rasterizers)[i].draw_triangles(band, jp->items[i], (*jp->survivors)[i]);
    }
  });
}

}  // namespace srp
