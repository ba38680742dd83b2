// The per-triangle pixel kernels of the CPU rasterizer: cpu_rasterizer.cpp projects, culls and
// sets up the triangles, these fill their pixels. Coverage is exact (every decision equals the
// sign of the double edge function evaluated from the lexicographically smaller endpoint of each
// edge, with the top-left rule), so shared edges leave no cracks and no double hits, and each
// pixel's bits depend only on the triangle and the pixel, never on the crop, the row band or the
// kernel's loop structure (see cpu_rasterizer.cpp's file comment).
#pragma once

#include <immintrin.h>

#include <cstdint>

namespace srp::raster {

// The buffers drawn into: depth (and labels when not null) of row length `width`; rows from
// row_end on belong to another caller and are never touched.
struct Surface {
  float* depth;
  int32_t* labels;
  int width, row_end;
};

// Pixel bounds of a triangle within the band, as doubles (a NaN bound makes the box empty).
struct Box {
  double xlo, xhi, ylo, yhi;
  bool empty() const { return !(xlo <= xhi && ylo <= yhi); }
};

// Draws one front-facing triangle given in positive-area order (A, B, C) (pixel coordinates u, v,
// 1/z per vertex) over `box` into `out` (nearer or empty wins, at most DepthRenderer::far_plane),
// writing `label` where labels is not null: the float kernel when
// the triangle passes setup_float's conditions, else the all-double one. Used for the triangles
// of the near-plane clipping path; draw_triangles sets up four at a time instead.
void draw_oriented(const Surface& out, const double* u, const double* v, const double* iz, const Box& box,
                   int32_t label);

// Triangles whose unclamped box (before clipping to the image or band) holds at most kSmallBox
// pixel centres are drawn four at a time, one per lane, in double (draw_small). The choice is
// made on the unclamped box so that it does not depend on the crop or the band.
constexpr int kSmallBox = 8;

// Four triangles in mesh order (the oriented order is (0, 2, 1)), their boxes within the band and
// their unclamped boxes (the first and last pixel centres in u and v).
struct Batch {
  __m256d u0, u1, u2, v0, v1, v2, iz0, iz1, iz2;
  __m256d xlo, xhi, ylo, yhi;
  __m256d uxlo, uxhi, uylo, uyhi;
};

// One triangle in positive-area order as lane 0 (and every other lane) of a batch; the band boxes
// (xlo .. yhi) are left unset, as setup_float does not read them.
Batch one_triangle_batch(const double* u, const double* v, const double* iz);

// Draws the lanes of `b` set in lanes_mask (each a front face with at least one pixel centre in
// its box) with exact double edge functions (the arithmetic of the all-double kernel).
void draw_small(const Surface& out, const Batch& b, int lanes_mask, int32_t label);

// The float kernel's per-triangle constants for four triangles (per lane; edges in the order
// opposite A, B, C of the positive-area order): edge values at the unclamped box's first pixel
// (ox, oy), their steps per row (du) and per column (-dv), the error bound of the float edge
// values, and 1/z of A, B, C.
struct FloatBatch {
  alignas(16) float e0[3][4];
  alignas(16) float du[3][4];
  alignas(16) float ndv[3][4];
  alignas(16) float bound[4];
  alignas(16) float iz[3][4];
  alignas(32) double ox[4];
  alignas(32) double oy[4];
};

// Sets up the lanes of `b` in lanes_mask for the float kernel and returns those whose float
// evaluation is tight enough (see the .cpp); the others must be drawn with draw_exact.
int setup_float(const Batch& b, int lanes_mask, FloatBatch& out);

// Draws lane `lane` of a set-up batch over its box, eight pixels at a time; u, v are the
// triangle's pixel coordinates in positive-area order (for the pixels decided in double).
void draw_float(const Surface& out, const FloatBatch& f, int lane, const double* u, const double* v, const Box& box,
                int32_t label);

// The all-double kernel for one triangle in positive-area order.
void draw_exact(const Surface& out, const double* u, const double* v, const double* iz, const Box& box,
                int32_t label);

}  // namespace srp::raster
