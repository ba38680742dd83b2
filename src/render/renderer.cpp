#include "render/renderer.hpp"

#include "render/cpu_rasterizer.hpp"
#include "render/osmesa_renderer.hpp"

namespace srp {

std::unique_ptr<DepthRenderer> make_renderer(RenderBackend backend, int threads) {
  if (backend == RenderBackend::OSMesa) return std::make_unique<OsmesaRenderer>();
  return std::make_unique<CpuRenderer>(threads);
}

}  // namespace srp
