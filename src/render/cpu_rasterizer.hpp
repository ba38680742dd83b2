// The CPU depth rasterizer. rasterize() is single-threaded and allocation-free once its scratch has
// grown (perception calls it from many threads at once, one Rasterizer each); CpuRenderer splits a
// render into row bands over a thread pool.
#pragma once

#include "render/renderer.hpp"

#include <vector>

namespace srp {

class ThreadPool;

class Rasterizer {
 public:
  // Draws items into depth/labels (see renderer.hpp for the contract) restricted to rows
  // [row_begin, row_end) of the camera's image.
  void rasterize(const Camera& camera, const RenderItem* items, size_t count, float* depth,
                 int32_t* labels, int row_begin, int row_end);
  void rasterize(const Camera& camera, const RenderItem* items, size_t count, float* depth,
                 int32_t* labels) {
    rasterize(camera, items, count, depth, labels, 0, camera.height);
  }

 private:
  std::vector<float> scratch_;  // projected vertices, reused between calls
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
