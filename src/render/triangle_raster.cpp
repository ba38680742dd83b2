// The CPU rasterizer's per-triangle kernels (see triangle_raster.hpp; the setup and the exactness
// argument are in cpu_rasterizer.cpp).
#include "render/triangle_raster.hpp"

#include "render/renderer.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstddef>

namespace srp::raster {

namespace {

// One oriented edge: E(P) = du * (Pv - bv) - dv * (Pu - bu), positive inside. (bu, bv) is the
// lexicographically smaller endpoint so that a shared edge is evaluated identically (negated) by
// both of its triangles. `thr` encodes the top-left rule: E >= 0 on top/left edges, E > 0
// (E >= DBL_MIN: non-zero values are multiples of 2^-64, far above it) elsewhere.
struct Edge {
  double du, dv, bu, bv, thr;
};

inline Edge make_edge(double ui, double vi, double uj, double vj) {
  Edge e;
  e.du = uj - ui;
  e.dv = vj - vi;
  const bool i_first = ui < uj || (ui == uj && vi < vj);
  e.bu = i_first ? ui : uj;
  e.bv = i_first ? vi : vj;
  // Image rows grow downwards and the triangle is oriented with positive area in (u, v): a top edge
  // is horizontal running towards +u, a left edge runs upwards (towards -v).
  const bool top_left = e.dv < 0 || (e.dv == 0 && e.du > 0);
  e.thr = top_left ? 0.0 : DBL_MIN;
  return e;
}


// Lane masks for 4 pixels, indexed by a movemask of the 4 double lanes.
alignas(16) const int32_t kLaneMask[16][4] = {
    {0, 0, 0, 0},   {-1, 0, 0, 0},   {0, -1, 0, 0},   {-1, -1, 0, 0},   {0, 0, -1, 0},   {-1, 0, -1, 0},
    {0, -1, -1, 0}, {-1, -1, -1, 0}, {0, 0, 0, -1},   {-1, 0, 0, -1},   {0, -1, 0, -1},  {-1, -1, 0, -1},
    {0, 0, -1, -1}, {-1, 0, -1, -1}, {0, -1, -1, -1}, {-1, -1, -1, -1}};


// 1 / dv of an edge for the row narrowing (0 for a horizontal edge, which cuts no row).
inline double inverse_slope(const Edge& e) { return e.dv != 0 ? 1.0 / e.dv : 0; }

// Narrows one row of a wide box to the span between its edge crossings, conservatively (the
// per-pixel test still decides): E(x) = r - dv (x - bu), r = du (y - bv), crosses 0 at
// bu + r / dv, and the inside lies left of it for dv > 0. Returns false for an empty span.
inline bool row_span(const Box& box, const Edge& ea, double ra, double ia, const Edge& eb, double rb, double ib,
                     const Edge& ec, double rc, double ic, int& xs, int& xe) {
  double lo = box.xlo, hi = box.xhi;
  const auto cut = [&](const Edge& e, double r, double inv) {
    if (e.dv == 0) return;
    const double xc = e.bu + r * inv;
    const double slack = 1e-6 * (1.0 + std::abs(xc));
    if (e.dv > 0) hi = std::min(hi, std::floor(xc + slack));
    else lo = std::max(lo, std::ceil(xc - slack));
  };
  cut(ea, ra, ia);
  cut(eb, rb, ib);
  cut(ec, rc, ic);
  if (!(lo <= hi)) return false;
  xs = int(lo);
  xe = int(hi);
  return true;
}

// raster_exact's decision for one pixel, with the same operations (so the same bits).
inline bool inside_exact(const Edge& ea, const Edge& eb, const Edge& ec, double px, double py) {
  const auto in = [&](const Edge& e) { return std::fma(-e.dv, px - e.bu, e.du * (py - e.bv)) >= e.thr; };
  return in(ea) && in(eb) && in(ec);
}

// The all-double kernel: four pixels of a row at a time, the edge values as exact as the inputs
// allow. Kept out of line so that every caller runs the very same instructions (GCC contracts
// a*b+c into FMAs per inlined copy, and the bits must not depend on the caller).
__attribute__((noinline)) void raster_exact(int width, float* depth, int32_t* labels, const double* u,
                                               const double* v, const double* iz, const Box& box,
                                               int32_t label) {
  const Edge ea = make_edge(u[1], v[1], u[2], v[2]);  // opposite A
  const Edge eb = make_edge(u[2], v[2], u[0], v[0]);  // opposite B
  const Edge ec = make_edge(u[0], v[0], u[1], v[1]);  // opposite C
  const __m256d ndva = _mm256_set1_pd(-ea.dv), ndvb = _mm256_set1_pd(-eb.dv), ndvc = _mm256_set1_pd(-ec.dv);
  const __m256d bua = _mm256_set1_pd(ea.bu), bub = _mm256_set1_pd(eb.bu), buc = _mm256_set1_pd(ec.bu);
  const __m256d tha = _mm256_set1_pd(ea.thr), thb = _mm256_set1_pd(eb.thr), thc = _mm256_set1_pd(ec.thr);
  const __m256d iza = _mm256_set1_pd(iz[0]), izb = _mm256_set1_pd(iz[1]), izc = _mm256_set1_pd(iz[2]);
  const __m256d lanes = _mm256_setr_pd(0, 1, 2, 3);
  const __m128 far = _mm_set1_ps(DepthRenderer::far_plane), zero = _mm_setzero_ps();
  const __m128i lab = _mm_set1_epi32(label);
  const int x0 = int(box.xlo), x1 = int(box.xhi), y0 = int(box.ylo), y1 = int(box.yhi);
  // Wide boxes: narrow each row to the span between the edge crossings (conservatively, the exact
  // per-pixel test still decides), so that big triangles do not pay for their empty box corners.
  const bool narrow = x1 - x0 >= 8;
  const double ia = narrow ? inverse_slope(ea) : 0, ib = narrow ? inverse_slope(eb) : 0,
               ic = narrow ? inverse_slope(ec) : 0;
  for (int y = y0; y <= y1; ++y) {
    const double py = double(y);
    const double ra = ea.du * (py - ea.bv), rb = eb.du * (py - eb.bv), rc = ec.du * (py - ec.bv);
    int xs = x0, xe = x1;
    if (narrow && !row_span(box, ea, ra, ia, eb, rb, ib, ec, rc, ic, xs, xe)) continue;
    const __m256d rav = _mm256_set1_pd(ra), rbv = _mm256_set1_pd(rb), rcv = _mm256_set1_pd(rc);
    const __m256d xev = _mm256_set1_pd(double(xe));
    float* drow = depth + size_t(y) * size_t(width);
    int32_t* lrow = labels ? labels + size_t(y) * size_t(width) : nullptr;
    for (int x = xs; x <= xe; x += 4) {
      const __m256d px = _mm256_add_pd(_mm256_set1_pd(double(x)), lanes);
      const __m256d wa = _mm256_fmadd_pd(ndva, _mm256_sub_pd(px, bua), rav);
      const __m256d wb = _mm256_fmadd_pd(ndvb, _mm256_sub_pd(px, bub), rbv);
      const __m256d wc = _mm256_fmadd_pd(ndvc, _mm256_sub_pd(px, buc), rcv);
      const __m256d in = _mm256_and_pd(
          _mm256_and_pd(_mm256_cmp_pd(wa, tha, _CMP_GE_OQ), _mm256_cmp_pd(wb, thb, _CMP_GE_OQ)),
          _mm256_and_pd(_mm256_cmp_pd(wc, thc, _CMP_GE_OQ), _mm256_cmp_pd(px, xev, _CMP_LE_OQ)));
      const int bits = _mm256_movemask_pd(in);
      if (bits == 0) continue;
      const __m256d sum = _mm256_add_pd(_mm256_add_pd(wa, wb), wc);
      const __m256d den = _mm256_fmadd_pd(wa, iza, _mm256_fmadd_pd(wb, izb, _mm256_mul_pd(wc, izc)));
      const __m128 zf = _mm256_cvtpd_ps(_mm256_div_pd(sum, den));
      if (x + 3 < width) {
        // Whole 4-pixel store: lanes outside the triangle rewrite their own value, which is safe
        // because a row belongs to one caller.
        const __m128 cur = _mm_loadu_ps(drow + x);
        const __m128 nearer = _mm_or_ps(_mm_cmpeq_ps(cur, zero), _mm_cmplt_ps(zf, cur));
        const __m128 ok = _mm_and_ps(_mm_and_ps(nearer, _mm_cmple_ps(zf, far)),
                                     _mm_load_ps(reinterpret_cast<const float*>(kLaneMask[bits])));
        if (_mm_movemask_ps(ok) == 0) continue;
        _mm_storeu_ps(drow + x, _mm_blendv_ps(cur, zf, ok));
        if (lrow) {
          const __m128i l = _mm_loadu_si128(reinterpret_cast<const __m128i*>(lrow + x));
          _mm_storeu_si128(reinterpret_cast<__m128i*>(lrow + x), _mm_blendv_epi8(l, lab, _mm_castps_si128(ok)));
        }
      } else {
        alignas(16) float zs[4];
        _mm_store_ps(zs, zf);
        for (int k = 0; k < 4; ++k) {
          if (!(bits >> k & 1)) continue;
          const float cur = drow[x + k];
          if ((cur == 0.0f || zs[k] < cur) && zs[k] <= DepthRenderer::far_plane) {
            drow[x + k] = zs[k];
            if (lrow) lrow[x + k] = label;
          }
        }
      }
    }
  }
}

// The float kernel's 8-pixel tiles, by shape s = log2(tile width) (1, 2, 4 or 8 pixels wide, so
// that the tall, narrow boxes of cylinder sides take 2-8 rows per step): lane l sits at column
// l % 2^s and row l / 2^s of the tile.
alignas(32) const float kTileDx[4][8] = {
    {0, 0, 0, 0, 0, 0, 0, 0}, {0, 1, 0, 1, 0, 1, 0, 1}, {0, 1, 2, 3, 0, 1, 2, 3}, {0, 1, 2, 3, 4, 5, 6, 7}};
alignas(32) const float kTileDy[4][8] = {
    {0, 1, 2, 3, 4, 5, 6, 7}, {0, 0, 1, 1, 2, 2, 3, 3}, {0, 0, 0, 0, 1, 1, 1, 1}, {0, 0, 0, 0, 0, 0, 0, 0}};

inline __m256 lane_mask8(int bits) {
  const __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  return _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(bits), bit), bit));
}

// make_edge for four triangles at once (bit-identical: only exact operations).
struct EdgeV {
  __m256d du, dv, bu, bv, thr;
};
inline EdgeV make_edge_v(__m256d ui, __m256d vi, __m256d uj, __m256d vj) {
  EdgeV e;
  e.du = _mm256_sub_pd(uj, ui);
  e.dv = _mm256_sub_pd(vj, vi);
  const __m256d i_first = _mm256_or_pd(
      _mm256_cmp_pd(ui, uj, _CMP_LT_OQ),
      _mm256_and_pd(_mm256_cmp_pd(ui, uj, _CMP_EQ_OQ), _mm256_cmp_pd(vi, vj, _CMP_LT_OQ)));
  e.bu = _mm256_blendv_pd(uj, ui, i_first);
  e.bv = _mm256_blendv_pd(vj, vi, i_first);
  const __m256d zero = _mm256_setzero_pd();
  const __m256d top_left = _mm256_or_pd(
      _mm256_cmp_pd(e.dv, zero, _CMP_LT_OQ),
      _mm256_and_pd(_mm256_cmp_pd(e.dv, zero, _CMP_EQ_OQ), _mm256_cmp_pd(e.du, zero, _CMP_GT_OQ)));
  e.thr = _mm256_andnot_pd(top_left, _mm256_set1_pd(DBL_MIN));
  return e;
}

// The 8 values of a tile of shape s (rows of 2^s values, 8 >> s rows, row stride w) at p, loaded
// into and stored from lanes 0-7 (lane l at row l >> s, column l % 2^s).
inline __m256 load_tile(const float* p, size_t w, int s) {
  switch (s) {
    case 3:
      return _mm256_loadu_ps(p);
    case 2:
      return _mm256_set_m128(_mm_loadu_ps(p + w), _mm_loadu_ps(p));
    case 1: {
      const auto pair = [&](size_t row) {  // rows row and row + 1 (__m64 may alias floats)
        return _mm_loadh_pi(_mm_loadl_pi(_mm_setzero_ps(), reinterpret_cast<const __m64*>(p + row * w)),
                            reinterpret_cast<const __m64*>(p + (row + 1) * w));
      };
      return _mm256_set_m128(pair(2), pair(0));
    }
    default:
      return _mm256_setr_ps(p[0], p[w], p[2 * w], p[3 * w], p[4 * w], p[5 * w], p[6 * w], p[7 * w]);
  }
}

inline void store_tile(float* p, size_t w, int s, __m256 x) {
  const __m128 lo = _mm256_castps256_ps128(x), hi = _mm256_extractf128_ps(x, 1);
  switch (s) {
    case 3:
      _mm256_storeu_ps(p, x);
      return;
    case 2:
      _mm_storeu_ps(p, lo);
      _mm_storeu_ps(p + w, hi);
      return;
    case 1:
      _mm_storel_pi(reinterpret_cast<__m64*>(p), lo);
      _mm_storeh_pi(reinterpret_cast<__m64*>(p + w), lo);
      _mm_storel_pi(reinterpret_cast<__m64*>(p + 2 * w), hi);
      _mm_storeh_pi(reinterpret_cast<__m64*>(p + 3 * w), hi);
      return;
    default: {
      alignas(32) float t[8];
      _mm256_store_ps(t, x);
      for (int k = 0; k < 8; ++k) p[size_t(k) * w] = t[k];
    }
  }
}

inline __m256i load_tile(const int32_t* p, size_t w, int s) {
  const auto q = [](const int32_t* a) { return reinterpret_cast<const __m128i*>(a); };
  switch (s) {
    case 3:
      return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
    case 2:
      return _mm256_set_m128i(_mm_loadu_si128(q(p + w)), _mm_loadu_si128(q(p)));
    case 1:
      return _mm256_set_m128i(_mm_unpacklo_epi64(_mm_loadl_epi64(q(p + 2 * w)), _mm_loadl_epi64(q(p + 3 * w))),
                              _mm_unpacklo_epi64(_mm_loadl_epi64(q(p)), _mm_loadl_epi64(q(p + w))));
    default:
      return _mm256_setr_epi32(p[0], p[w], p[2 * w], p[3 * w], p[4 * w], p[5 * w], p[6 * w], p[7 * w]);
  }
}

inline void store_tile(int32_t* p, size_t w, int s, __m256i x) {
  const auto q = [](int32_t* a) { return reinterpret_cast<__m128i*>(a); };
  const __m128i lo = _mm256_castsi256_si128(x), hi = _mm256_extracti128_si256(x, 1);
  switch (s) {
    case 3:
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), x);
      return;
    case 2:
      _mm_storeu_si128(q(p), lo);
      _mm_storeu_si128(q(p + w), hi);
      return;
    case 1:
      _mm_storel_epi64(q(p), lo);
      _mm_storel_epi64(q(p + w), _mm_unpackhi_epi64(lo, lo));
      _mm_storel_epi64(q(p + 2 * w), hi);
      _mm_storel_epi64(q(p + 3 * w), _mm_unpackhi_epi64(hi, hi));
      return;
    default: {
      alignas(32) int32_t t[8];
      _mm256_store_si256(reinterpret_cast<__m256i*>(t), x);
      for (int k = 0; k < 8; ++k) p[size_t(k) * w] = t[k];
    }
  }
}

inline __m256d abs_pd(__m256d x) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), x); }

}  // namespace

// The float kernel's setup, four triangles at a time in double. Per edge, with (ox, oy) the first
// pixel of the unclamped box (a function of the triangle alone), E at pixel (ox + kx, oy + ky) is
// E0 + ky du - kx dv; the kernel evaluates it in float as fma(kx, -dv, fma(ky, du, E0)) from E0,
// du and dv rounded to float. Each of the five roundings errs by at most 2^-24 of a magnitude
// below M = |E0| + ky_max |du| + kx_max |dv|, so |E_float - E| < 2^-21 M =: B (the double E
// differs from the exact one by ~2^-52 M). A pixel whose three E_float exceed the largest B is
// inside, one with an E_float below minus it outside, and only the rest (within ~1e-6 px of an
// edge) get raster_exact's test: the coverage is raster_exact's, pixel for pixel. Depth: 1/z is
// interpolated with the float values normalised by their sum S (twice the area); their errors
// move 1/z by at most 2 sum(B) / S (iz_max - iz_min), which must stay below 2^-17 iz_min (8 um at
// 1 m), and 2 sum(B) below 2^-10 S, or the lane fails (slivers and triangles spanning a large
// depth range, ~5 % of a perception run's): draw_exact draws those.
int setup_float(const Batch& b, int lanes_mask, FloatBatch& out) {
  const EdgeV e[3] = {make_edge_v(b.u2, b.v2, b.u1, b.v1), make_edge_v(b.u1, b.v1, b.u0, b.v0),
                      make_edge_v(b.u0, b.v0, b.u2, b.v2)};
  const __m256d kx_max = _mm256_sub_pd(b.uxhi, b.uxlo), ky_max = _mm256_sub_pd(b.uyhi, b.uylo);
  const __m256d neg = _mm256_set1_pd(-0.0);
  __m256d sum_e0 = _mm256_setzero_pd(), sum_b = _mm256_setzero_pd(), max_b = _mm256_setzero_pd();
  for (int k = 0; k < 3; ++k) {
    const __m256d ndv = _mm256_xor_pd(e[k].dv, neg);
    const __m256d e0 = _mm256_fmadd_pd(ndv, _mm256_sub_pd(b.uxlo, e[k].bu),
                                       _mm256_mul_pd(e[k].du, _mm256_sub_pd(b.uylo, e[k].bv)));
    const __m256d m = _mm256_fmadd_pd(ky_max, abs_pd(e[k].du), _mm256_fmadd_pd(kx_max, abs_pd(e[k].dv), abs_pd(e0)));
    const __m256d bk = _mm256_mul_pd(_mm256_set1_pd(0x1p-21), m);
    sum_e0 = _mm256_add_pd(sum_e0, e0);
    sum_b = _mm256_add_pd(sum_b, bk);
    max_b = _mm256_max_pd(max_b, bk);
    _mm_store_ps(out.e0[k], _mm256_cvtpd_ps(e0));
    _mm_store_ps(out.du[k], _mm256_cvtpd_ps(e[k].du));
    _mm_store_ps(out.ndv[k], _mm256_cvtpd_ps(ndv));
  }
  _mm_store_ps(out.bound, _mm256_cvtpd_ps(_mm256_mul_pd(max_b, _mm256_set1_pd(1 + 0x1p-20))));  // still above
  _mm_store_ps(out.iz[0], _mm256_cvtpd_ps(b.iz0));  // oriented order (0, 2, 1)
  _mm_store_ps(out.iz[1], _mm256_cvtpd_ps(b.iz2));
  _mm_store_ps(out.iz[2], _mm256_cvtpd_ps(b.iz1));
  _mm256_store_pd(out.ox, b.uxlo);
  _mm256_store_pd(out.oy, b.uylo);
  const __m256d izmin = _mm256_min_pd(b.iz0, _mm256_min_pd(b.iz1, b.iz2));
  const __m256d izmax = _mm256_max_pd(b.iz0, _mm256_max_pd(b.iz1, b.iz2));
  const __m256d bsum2 = _mm256_add_pd(sum_b, sum_b);
  const __m256d range = _mm256_set1_pd(0x1p20);
  const __m256d ok = _mm256_and_pd(
      _mm256_and_pd(_mm256_cmp_pd(kx_max, range, _CMP_LT_OQ), _mm256_cmp_pd(ky_max, range, _CMP_LT_OQ)),
      _mm256_and_pd(_mm256_cmp_pd(bsum2, _mm256_mul_pd(_mm256_set1_pd(0x1p-10), sum_e0), _CMP_LE_OQ),
                    _mm256_cmp_pd(_mm256_mul_pd(bsum2, _mm256_sub_pd(izmax, izmin)),
                                  _mm256_mul_pd(_mm256_set1_pd(0x1p-17), _mm256_mul_pd(sum_e0, izmin)), _CMP_LE_OQ)));
  return _mm256_movemask_pd(ok) & lanes_mask;
}

namespace {

// draw_float's tile loop for one tile shape (a compile-time constant, so that the tile loads and
// stores and the lane arithmetic are specialised).
template <int kShape>
void float_tiles(const Surface& out, const FloatBatch& f, int lane, const double* u, const double* v, const Box& box,
                 int32_t label) {
  const int width = out.width;
  float* const depth = out.depth;
  int32_t* const labels = out.labels;
  const __m256 e0a = _mm256_set1_ps(f.e0[0][lane]), e0b = _mm256_set1_ps(f.e0[1][lane]),
               e0c = _mm256_set1_ps(f.e0[2][lane]);
  const __m256 dua = _mm256_set1_ps(f.du[0][lane]), dub = _mm256_set1_ps(f.du[1][lane]),
               duc = _mm256_set1_ps(f.du[2][lane]);
  const __m256 ndva = _mm256_set1_ps(f.ndv[0][lane]), ndvb = _mm256_set1_ps(f.ndv[1][lane]),
               ndvc = _mm256_set1_ps(f.ndv[2][lane]);
  const __m256 bound = _mm256_set1_ps(f.bound[lane]), nbound = _mm256_set1_ps(-f.bound[lane]);
  const __m256 iza = _mm256_set1_ps(f.iz[0][lane]), izb = _mm256_set1_ps(f.iz[1][lane]),
               izc = _mm256_set1_ps(f.iz[2][lane]);
  const double ox = f.ox[lane], oy = f.oy[lane];
  const __m256 far = _mm256_set1_ps(DepthRenderer::far_plane);
  const int x0 = int(box.xlo), x1 = int(box.xhi), y0 = int(box.ylo), y1 = int(box.yhi);
  const int box_width = x1 - x0 + 1;
  constexpr int shape = kShape;
  constexpr int tile_w = 1 << shape, tile_h = 8 >> shape;
  const __m256 ldx = _mm256_load_ps(kTileDx[shape]), ldy = _mm256_load_ps(kTileDy[shape]);
  const __m256 step = _mm256_set1_ps(float(tile_w));
  const __m256 ky_last = _mm256_set1_ps(float(double(y1) - oy));
  // Wide boxes (shape 3 only: one row per tile): each row narrowed to the edge crossings.
  const bool narrow = kShape == 3 && box_width >= 9;
  Edge e[3];
  double inv[3] = {0, 0, 0};
  if (narrow) {
    e[0] = make_edge(u[1], v[1], u[2], v[2]);
    e[1] = make_edge(u[2], v[2], u[0], v[0]);
    e[2] = make_edge(u[0], v[0], u[1], v[1]);
    for (int k = 0; k < 3; ++k) inv[k] = inverse_slope(e[k]);
  }
  alignas(32) float zs[8];
  for (int y = y0; y <= y1; y += tile_h) {
    int xs = x0, xe = x1;
    if (narrow) {
      const double py = double(y);
      if (!row_span(box, e[0], e[0].du * (py - e[0].bv), inv[0], e[1], e[1].du * (py - e[1].bv), inv[1], e[2],
                    e[2].du * (py - e[2].bv), inv[2], xs, xe))
        continue;
    }
    const __m256 ky = _mm256_add_ps(_mm256_set1_ps(float(double(y) - oy)), ldy);
    const __m256 ra = _mm256_fmadd_ps(ky, dua, e0a), rb = _mm256_fmadd_ps(ky, dub, e0b),
                 rc = _mm256_fmadd_ps(ky, duc, e0c);
    const __m256 rows_ok = _mm256_cmp_ps(ky, ky_last, _CMP_LE_OQ);
    const __m256 kx_last = _mm256_set1_ps(float(double(xe) - ox));
    __m256 kx = _mm256_add_ps(_mm256_set1_ps(float(double(xs) - ox)), ldx);
    for (int x = xs; x <= xe; x += tile_w, kx = _mm256_add_ps(kx, step)) {
      const __m256 wa = _mm256_fmadd_ps(kx, ndva, ra), wb = _mm256_fmadd_ps(kx, ndvb, rb),
                   wc = _mm256_fmadd_ps(kx, ndvc, rc);
      const __m256 valid = _mm256_and_ps(rows_ok, _mm256_cmp_ps(kx, kx_last, _CMP_LE_OQ));
      const __m256 wmin = _mm256_min_ps(wa, _mm256_min_ps(wb, wc));
      const int maybe = _mm256_movemask_ps(_mm256_and_ps(_mm256_cmp_ps(wmin, nbound, _CMP_GE_OQ), valid));
      // (no early exit: whether a tile holds anything is unpredictable)
      int bits = maybe & _mm256_movemask_ps(_mm256_cmp_ps(wmin, bound, _CMP_GT_OQ));
      if (bits != maybe) {
        const Edge ex[3] = {make_edge(u[1], v[1], u[2], v[2]), make_edge(u[2], v[2], u[0], v[0]),
                            make_edge(u[0], v[0], u[1], v[1])};
        for (int unsure = maybe & ~bits; unsure; unsure &= unsure - 1) {
          const int l = __builtin_ctz(unsigned(unsure));
          if (inside_exact(ex[0], ex[1], ex[2], double(x + (l & (tile_w - 1))), double(y + (l >> shape))))
            bits |= 1 << l;
        }
        if (bits == 0) continue;
      }
      // Associated as the sum, so that a triangle of constant depth gets that depth exactly.
      const __m256 sum = _mm256_add_ps(_mm256_add_ps(wa, wb), wc);
      const __m256 den = _mm256_fmadd_ps(wc, izc, _mm256_fmadd_ps(wb, izb, _mm256_mul_ps(wa, iza)));
      const __m256 z = _mm256_div_ps(sum, den);
      float* d = depth + size_t(y) * size_t(width) + size_t(x);
      int32_t* l = labels ? labels + size_t(y) * size_t(width) + size_t(x) : nullptr;
      // Whole tiles where the tile's rows lie in the band and its columns in the image (all but
      // the image's last rows or columns), without a branch on what they hold: lanes outside the
      // triangle rewrite their own value, which is safe because a row belongs to one caller.
      if (x + tile_w <= width && y + tile_h <= out.row_end) {
        const size_t w = size_t(width);
        const __m256 cur = load_tile(d, w, shape);
        const __m256 nearer =
            _mm256_or_ps(_mm256_cmp_ps(cur, _mm256_setzero_ps(), _CMP_EQ_OQ), _mm256_cmp_ps(z, cur, _CMP_LT_OQ));
        const __m256 ok = _mm256_and_ps(_mm256_and_ps(nearer, _mm256_cmp_ps(z, far, _CMP_LE_OQ)), lane_mask8(bits));
        store_tile(d, w, shape, _mm256_blendv_ps(cur, z, ok));
        if (l)
          store_tile(l, w, shape, _mm256_blendv_epi8(load_tile(l, w, shape), _mm256_set1_epi32(label),
                                                     _mm256_castps_si256(ok)));
        continue;
      }
      _mm256_store_ps(zs, z);
      for (int todo = bits; todo; todo &= todo - 1) {
        const int k = __builtin_ctz(unsigned(todo));
        const size_t i = size_t(k >> shape) * size_t(width) + size_t(k & (tile_w - 1));
        const float cur = d[i];
        if ((cur == 0.0f || zs[k] < cur) && zs[k] <= DepthRenderer::far_plane) {
          d[i] = zs[k];
          if (l) l[i] = label;
        }
      }
    }
  }
}

}  // namespace

void draw_float(const Surface& out, const FloatBatch& f, int lane, const double* u, const double* v, const Box& box,
                int32_t label) {
  const int box_width = int(box.xhi) - int(box.xlo) + 1;
  if (box_width <= 1) float_tiles<0>(out, f, lane, u, v, box, label);
  else if (box_width <= 2) float_tiles<1>(out, f, lane, u, v, box, label);
  else if (box_width <= 4) float_tiles<2>(out, f, lane, u, v, box, label);
  else float_tiles<3>(out, f, lane, u, v, box, label);
}

void draw_exact(const Surface& out, const double* u, const double* v, const double* iz, const Box& box,
                int32_t label) {
  raster_exact(out.width, out.depth, out.labels, u, v, iz, box, label);
}

// Four triangles, one per lane, visiting box pixel s = 0, 1, ... of every lane together. The
// arithmetic per pixel is exactly raster_exact's.
void draw_small(const Surface& out, const Batch& b, int lanes_mask, int32_t label) {
  const int width = out.width;
  float* const depth = out.depth;
  int32_t* const labels = out.labels;
  const EdgeV ea = make_edge_v(b.u2, b.v2, b.u1, b.v1);  // opposite A = vertex 0
  const EdgeV eb = make_edge_v(b.u1, b.v1, b.u0, b.v0);  // opposite B = vertex 2
  const EdgeV ec = make_edge_v(b.u0, b.v0, b.u2, b.v2);  // opposite C = vertex 1
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d w = _mm256_add_pd(_mm256_sub_pd(b.xhi, b.xlo), one);
  const __m256d cnt = _mm256_mul_pd(w, _mm256_add_pd(_mm256_sub_pd(b.yhi, b.ylo), one));
  const __m256d inv_w = _mm256_div_pd(one, w);
  alignas(32) double cnts[4];
  _mm256_store_pd(cnts, cnt);
  int max_cnt = 0;
  for (int k = 0; k < 4; ++k)
    if (lanes_mask >> k & 1) max_cnt = std::max(max_cnt, int(cnts[k]));
  const __m256d lane_sel = _mm256_castsi256_pd(_mm256_setr_epi64x(-int64_t(lanes_mask & 1), -int64_t(lanes_mask >> 1 & 1),
                                                                  -int64_t(lanes_mask >> 2 & 1), -int64_t(lanes_mask >> 3 & 1)));
  alignas(32) double xs[4], ys[4];
  alignas(16) float zs[4];
  for (int s = 0; s < max_cnt; ++s) {
    const __m256d sv = _mm256_set1_pd(double(s));
    // Box pixel s of each lane: row q = floor(s / w) (s + 0.5 keeps the quotient off integers).
    const __m256d q = _mm256_floor_pd(_mm256_mul_pd(_mm256_add_pd(sv, _mm256_set1_pd(0.5)), inv_w));
    const __m256d px = _mm256_add_pd(b.xlo, _mm256_sub_pd(sv, _mm256_mul_pd(q, w)));
    const __m256d py = _mm256_add_pd(b.ylo, q);
    const __m256d ra = _mm256_mul_pd(ea.du, _mm256_sub_pd(py, ea.bv));
    const __m256d rb = _mm256_mul_pd(eb.du, _mm256_sub_pd(py, eb.bv));
    const __m256d rc = _mm256_mul_pd(ec.du, _mm256_sub_pd(py, ec.bv));
    const __m256d neg = _mm256_set1_pd(-0.0);
    const __m256d wa = _mm256_fmadd_pd(_mm256_xor_pd(ea.dv, neg), _mm256_sub_pd(px, ea.bu), ra);
    const __m256d wb = _mm256_fmadd_pd(_mm256_xor_pd(eb.dv, neg), _mm256_sub_pd(px, eb.bu), rb);
    const __m256d wc = _mm256_fmadd_pd(_mm256_xor_pd(ec.dv, neg), _mm256_sub_pd(px, ec.bu), rc);
    const __m256d in = _mm256_and_pd(
        _mm256_and_pd(_mm256_cmp_pd(wa, ea.thr, _CMP_GE_OQ), _mm256_cmp_pd(wb, eb.thr, _CMP_GE_OQ)),
        _mm256_and_pd(_mm256_cmp_pd(wc, ec.thr, _CMP_GE_OQ),
                      _mm256_and_pd(lane_sel, _mm256_cmp_pd(sv, cnt, _CMP_LT_OQ))));
    const int bits = _mm256_movemask_pd(in);
    if (bits == 0) continue;
    const __m256d sum = _mm256_add_pd(_mm256_add_pd(wa, wb), wc);
    const __m256d den = _mm256_fmadd_pd(wa, b.iz0, _mm256_fmadd_pd(wb, b.iz2, _mm256_mul_pd(wc, b.iz1)));
    _mm_store_ps(zs, _mm256_cvtpd_ps(_mm256_div_pd(sum, den)));
    _mm256_store_pd(xs, px);
    _mm256_store_pd(ys, py);
    int todo = bits;
    while (todo) {
      const int k = __builtin_ctz(unsigned(todo));
      todo &= todo - 1;
      const size_t i = size_t(int64_t(ys[k])) * size_t(width) + size_t(int64_t(xs[k]));
      const float zf = zs[k];
      const float cur = depth[i];
      if ((cur == 0.0f || zf < cur) && zf <= DepthRenderer::far_plane) {
        depth[i] = zf;
        if (labels) labels[i] = label;
      }
    }
  }
}

Batch one_triangle_batch(const double* u, const double* v, const double* iz) {
  Batch b;
  b.u0 = _mm256_set1_pd(u[0]), b.u2 = _mm256_set1_pd(u[1]), b.u1 = _mm256_set1_pd(u[2]);
  b.v0 = _mm256_set1_pd(v[0]), b.v2 = _mm256_set1_pd(v[1]), b.v1 = _mm256_set1_pd(v[2]);
  b.iz0 = _mm256_set1_pd(iz[0]), b.iz2 = _mm256_set1_pd(iz[1]), b.iz1 = _mm256_set1_pd(iz[2]);
  b.uxlo = _mm256_set1_pd(std::ceil(std::min(u[0], std::min(u[1], u[2]))));
  b.uxhi = _mm256_set1_pd(std::floor(std::max(u[0], std::max(u[1], u[2]))));
  b.uylo = _mm256_set1_pd(std::ceil(std::min(v[0], std::min(v[1], v[2]))));
  b.uyhi = _mm256_set1_pd(std::floor(std::max(v[0], std::max(v[1], v[2]))));
  return b;
}

// One triangle in positive-area order through the same setup as a batch (lane 0).
void draw_oriented(const Surface& out, const double* u, const double* v, const double* iz, const Box& box,
                   int32_t label) {
  FloatBatch f;
  if (setup_float(one_triangle_batch(u, v, iz), 1, f)) draw_float(out, f, 0, u, v, box, label);
  else raster_exact(out.width, out.depth, out.labels, u, v, iz, box, label);
}

}  // namespace srp::raster
