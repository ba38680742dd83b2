// The CPU depth rasterizer. rasterize() is single-threaded and allocation-free once its scratch has
// grown (perception calls it from many threads at once, one Rasterizer each); CpuRenderer splits a
// render into row bands over a thread pool.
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
  struct Target;  // the camera, buffers and row band of one call (defined in the .cpp)
  void project_vertices(const Target& t, const RenderItem& item);
  void draw_triangles(const Target& t, const RenderItem& item);
  void draw_clipped(const Target& t, const uint32_t idx[3], int32_t label);

  // Per-vertex scratch of the item being drawn (structure of arrays), grown once and reused:
  // camera-frame x, y, z (for near-plane clipping) and the pixel coordinates u, v (exact on a
  // 2^-32 px grid, see the .cpp) and 1/z used by the triangle setup.
  std::vector<float> cx_, cy_, cz_;
  std::vector<double> u_, v_, iz_;
};

class CpuRenderer : public DepthRenderer {
 public:
  explicit CpuRenderer(int threads);
  ~CpuRenderer() override;
  void render(const Camera& camera, const RenderItem* items, size_t count, float* depth,
              int32_t* labels) override;

 private:
  std::unique_ptr<ThreadPool> pool_;
  std::vector<Rasterizer> rasterizers_;
};

}  // namespace srp
