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
//    plane equations gave millimetre noise, integer snapping 7 mm).
// Speed: per-triangle setup dominates (most triangles cover 1-6 px), so vertices are transformed and
// projected once per item into scratch and the triangle loop rejects back faces and empty boxes
// before any setup.
#include "render/cpu_rasterizer.hpp"

#include "core/error.hpp"
#include "core/thread_pool.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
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

constexpr double kGrid = 0x1p32;
constexpr double kInvGrid = 0x1p-32;
// Rounds a pixel offset to the 2^-32 px grid (a no-op for floats of magnitude >= 2^-9).
inline double snap(double x) { return std::rint(x * kGrid) * kInvGrid; }

// Pixel-range helpers that turn NaN into "empty" (every comparison with NaN is false).
inline double clamp_lo(double x, double lo) { return x > lo ? x : (x == x ? lo : x); }
inline double clamp_hi(double x, double hi) { return x < hi ? x : (x == x ? hi : x); }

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

// Draws one projected triangle (vertices in pixel coordinates on the snapped grid, iz = 1/z) into
// the target's rows, culling it when it faces away (non-negative area in image coordinates, whose
// v axis points down) or covers no pixel centre of the band.
inline void fill_triangle(const int width, const int row_begin, const int row_end, float* depth,
                          int32_t* labels, const double* u, const double* v, const double* iz,
                          int32_t label) {
  const double area = (u[1] - u[0]) * (v[2] - v[0]) - (v[1] - v[0]) * (u[2] - u[0]);
  if (!(area < 0)) return;  // back face, edge-on or NaN
  const double umin = std::min(u[0], std::min(u[1], u[2]));
  const double umax = std::max(u[0], std::max(u[1], u[2]));
  const double vmin = std::min(v[0], std::min(v[1], v[2]));
  const double vmax = std::max(v[0], std::max(v[1], v[2]));
  const double xlo = clamp_lo(std::ceil(umin), 0.0);
  const double xhi = clamp_hi(std::floor(umax), double(width - 1));
  const double ylo = clamp_lo(std::ceil(vmin), double(row_begin));
  const double yhi = clamp_hi(std::floor(vmax), double(row_end - 1));
  if (!(xlo <= xhi && ylo <= yhi)) return;

  // Orient with positive area: vertex order (0, 2, 1). Edge k is opposite oriented vertex k.
  const int A = 0, B = 2, C = 1;
  const Edge ea = make_edge(u[B], v[B], u[C], v[C]);
  const Edge eb = make_edge(u[C], v[C], u[A], v[A]);
  const Edge ec = make_edge(u[A], v[A], u[B], v[B]);
  const double iza = iz[A], izb = iz[B], izc = iz[C];

  const int x0 = int(xlo), x1 = int(xhi), y0 = int(ylo), y1 = int(yhi);
  for (int y = y0; y <= y1; ++y) {
    const double py = double(y);
    const double ra = ea.du * (py - ea.bv);
    const double rb = eb.du * (py - eb.bv);
    const double rc = ec.du * (py - ec.bv);
    float* drow = depth + size_t(y) * size_t(width);
    int32_t* lrow = labels ? labels + size_t(y) * size_t(width) : nullptr;
    for (int x = x0; x <= x1; ++x) {
      const double px = double(x);
      const double wa = std::fma(-ea.dv, px - ea.bu, ra);
      const double wb = std::fma(-eb.dv, px - eb.bu, rb);
      const double wc = std::fma(-ec.dv, px - ec.bu, rc);
      if (!(wa >= ea.thr && wb >= eb.thr && wc >= ec.thr)) continue;
      const double z = ((wa + wb) + wc) / std::fma(wa, iza, std::fma(wb, izb, wc * izc));
      const float zf = float(z);
      const float cur = drow[x];
      if ((cur == 0.0f || zf < cur) && zf <= DepthRenderer::far_plane) {
        drow[x] = zf;
        if (lrow) lrow[x] = label;
      }
    }
  }
}

}  // namespace

void Rasterizer::project_vertices(const Target& t, const RenderItem& item) {
  const Mesh& mesh = *item.mesh;
  const size_t n = mesh.vertices.size();
  if (u_.size() < n) {
    cx_.resize(n);
    cy_.resize(n);
    cz_.resize(n);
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
  double* ou = u_.data();
  double* ov = v_.data();
  double* oiz = iz_.data();
  for (size_t i = 0; i < n; ++i) {
    const float x = src[3 * i], y = src[3 * i + 1], z = src[3 * i + 2];
    const float X = r00 * x + r01 * y + r02 * z + p0;
    const float Y = r10 * x + r11 * y + r12 * z + p1;
    const float Z = r20 * x + r21 * y + r22 * z + p2;
    ox[i] = X;
    oy[i] = Y;
    oz[i] = Z;
    // Vertices nearer than the near plane are only used through the clipping path; projecting them
    // at the plane keeps the (unused) values finite.
    const float zc = Z < near ? near : Z;
    const float inv = 1.0f / zc;
    ou[i] = snap(double(fx * X * inv)) + cxq;
    ov[i] = snap(double(fy * Y * inv)) + cyq;
    oiz[i] = 1.0 / double(zc);
  }
}

// A triangle with a vertex nearer than the near plane: Sutherland-Hodgman against z = near in the
// camera frame, then a fan of at most two triangles. Intersections are computed from the endpoint
// with the smaller vertex index so that neighbouring triangles get the same new vertex.
void Rasterizer::draw_clipped(const Target& t, const uint32_t idx[3], int32_t label) {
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

void Rasterizer::draw_triangles(const Target& t, const RenderItem& item) {
  const Mesh& mesh = *item.mesh;
  const float near = DepthRenderer::near_plane;
  const float* z = cz_.data();
  const double* u = u_.data();
  const double* v = v_.data();
  const double* iz = iz_.data();
  for (const auto& tri : mesh.triangles) {
    const uint32_t i0 = tri[0], i1 = tri[1], i2 = tri[2];
    if (z[i0] < near || z[i1] < near || z[i2] < near) {
      draw_clipped(t, tri.data(), item.label);
      continue;
    }
    const double u3[3] = {u[i0], u[i1], u[i2]};
    const double v3[3] = {v[i0], v[i1], v[i2]};
    const double iz3[3] = {iz[i0], iz[i1], iz[i2]};
    fill_triangle(t.width, t.row_begin, t.row_end, t.depth, t.labels, u3, v3, iz3, item.label);
  }
}

void Rasterizer::rasterize(const Camera& camera, const RenderItem* items, size_t count, float* depth,
                           int32_t* labels, int row_begin, int row_end) {
  if (count == 0) return;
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
  if (row_begin == row_end) return;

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
  for (size_t i = 0; i < count; ++i) {
    const RenderItem& item = items[i];
    if (!item.mesh)
      fail(SRP_E_INVALID_ARG, "Rasterizer::rasterize: items[" + std::to_string(i) + "].mesh is null");
    if (item.mesh->triangles.empty()) continue;
    project_vertices(t, item);
    draw_triangles(t, item);
  }
}

CpuRenderer::CpuRenderer(int threads)
    : pool_(std::make_unique<ThreadPool>(threads)), rasterizers_(size_t(pool_->size())) {}

CpuRenderer::~CpuRenderer() = default;

void CpuRenderer::render(const Camera& camera, const RenderItem* items, size_t count, float* depth,
                         int32_t* labels) {
  if (count == 0) return;
  const int threads = pool_->size();
  if (threads == 1 || camera.height < 2) {
    rasterizers_[0].rasterize(camera, items, count, depth, labels);
    return;
  }
  // Row bands, two per thread so that a busy band does not leave a thread idle for long. Each band
  // re-projects the vertices (cheap next to rasterising); per-pixel results do not depend on the
  // band, so any thread count gives the same bytes.
  const int bands = std::min(camera.height, 2 * threads);
  struct Job {
    const Camera* camera;
    const RenderItem* items;
    size_t count;
    float* depth;
    int32_t* labels;
    int bands;
    std::vector<Rasterizer>* rasterizers;
  } job{&camera, items, count, depth, labels, bands, &rasterizers_};
  const Job* jp = &job;  // one pointer keeps the std::function in its small buffer (no allocation)
  pool_->parallel_for(size_t(bands), 1, [jp](size_t begin, size_t end, int slot) {
    for (size_t b = begin; b < end; ++b) {
      const int h = jp->camera->height;
      const int r0 = int(int64_t(h) * int64_t(b) / jp->bands);
      const int r1 = int(int64_t(h) * int64_t(b + 1) / jp->bands);
      (*jp->rasterizers)[size_t(slot)].rasterize(*jp->camera, jp->items, jp->count, jp->depth,
                                                  jp->labels, r0, r1);
    }
  });
}

}  // namespace srp
