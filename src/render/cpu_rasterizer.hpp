// The CPU depth rasterizer. rasterize() is single-threaded and allocation-free once its scratch has
// grown (perception calls it from many threads at once, one Rasterizer each); CpuRenderer splits a
// large render into row bands over a thread pool and draws small ones on the calling thread.
#pragma once

#include "render/renderer.hpp"

#include <cstdint>
#include <vector>

namespace srp {

class ThreadPool;

class Rasterizer {
 public:
  // Draws items into depth/labels (see renderer.hpp for the contract) restricted to rows
  // [row_begin, row_end) of the camera's image. labels may be null (depth only). Meshes must be
  // valid (validate_mesh: indices in range); an item with a null mesh, a null depth buffer, bad
  // intrinsics or rows outside the image throw SRP_E_INVALID_ARG. The result does not depend on the
  // row split, and an ROI camera at scale 1 (Camera::crop) reproduces the full render's bytes.
  void rasterize(const Camera& camera, const RenderItem* items, size_t count, float* depth,
                 int32_t* labels, int row_begin, int row_end);
  void rasterize(const Camera& camera, const RenderItem* items, size_t count, float* depth,
                 int32_t* labels) {
    rasterize(camera, items, count, depth, labels, 0, camera.height);
  }

 private:
  friend class CpuRenderer;
  struct Target;  // the camera, buffers and row band of one call (defined in the .cpp)
  // Checks the arguments (throws as rasterize documents) and describes rows [row_begin, row_end).
  static Target make_target(const Camera& camera, const RenderItem* items, size_t count, float* depth,
                            int32_t* labels, int row_begin, int row_end);
  // Projects the item into the scratch and culls its triangles against t's rows; returns the
  // number of survivors, which draw_triangles (read-only on the scratch: several row bands may
  // draw from one prepared item at once) then draws into any band within those rows.
  size_t prepare(const Target& t, const RenderItem& item);
  void project_vertices(const Target& t, const RenderItem& item);
  size_t cull_triangles(const Target& t, const RenderItem& item);
  void draw_triangles(const Target& t, const RenderItem& item, size_t survivors) const;
  void draw_clipped(const Target& t, const uint32_t idx[3], int32_t label) const;

  // Per-vertex scratch of the item being drawn (structure of arrays), grown once and reused:
  // camera-frame x, y, z (for near-plane clipping), the pixel coordinates u, v (exact on a 2^-32 px
  // grid, see the .cpp) and 1/z used by the triangle setup, and (u, v) pairs rounded to float for
  // the conservative 8-wide culling pass.
  std::vector<float> cx_, cy_, cz_, uvf_;
  std::vector<double> u_, v_, iz_;
  // Vertex indices of the triangles that survive the culling pass, in mesh order (SoA).
  std::vector<int32_t> s0_, s1_, s2_;
};

class CpuRenderer : public DepthRenderer {
 public:
  explicit CpuRenderer(int threads);
  ~CpuRenderer() override;
  void render(const Camera& camera, const RenderItem* items, size_t count, float* depth,
              int32_t* labels) override;

 private:
  std::unique_ptr<ThreadPool> pool_;
  std::vector<Rasterizer> rasterizers_;  // [0] for one-thread renders; one per item for banded ones
  std::vector<size_t> survivors_;        // per item of a banded render
};

}  // namespace srp
