// The OSMesa (OpenGL on llvmpipe) reference renderer. Writes linear view-space z to an R32F colour
// attachment and the label to an R32I one, so the depth is exact rather than read back from a
// non-linear depth buffer. One OpenGL context per renderer; calls are serialised by a process-wide
// lock because OSMesa makes a context current per thread.
#pragma once

#include "render/renderer.hpp"

#include <memory>

namespace srp {

class OsmesaRenderer : public DepthRenderer {
 public:
  OsmesaRenderer();  // throws SRP_E_BACKEND when no context can be made
  ~OsmesaRenderer() override;
  void render(const Camera& camera, const RenderItem* items, size_t count, float* depth,
              int32_t* labels) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace srp
