// Depth + label rendering of multi-object scenes. Two backends behind one interface: the library's
// CPU rasterizer (fast, used by perception) and OSMesa (OpenGL, the reference).
//
// Contract shared by both backends:
//  - The output is camera.width x camera.height, row-major, no padding.
//  - depth: metres along the optical axis (z), 0 = nothing. labels: RenderItem::label of the nearest
//    surface, untouched where nothing is drawn.
//  - Rendering composites over what the buffers hold: a pixel is overwritten only where the new
//    surface is nearer than the buffer's depth (0 in the buffer means empty). Callers start from 0 /
//    -1 for a plain render, or from a background render for compositing.
//  - A pixel is covered when its centre (integer pixel coordinates, see core/camera.hpp) lies inside
//    the projected triangle (top-left fill rule). Meshes are closed with counter-clockwise outward
//    triangles; back faces (facing away from the camera centre) are culled. Triangles with a vertex
//    nearer than `near_plane` are clipped against that plane.
#pragma once

#include "core/camera.hpp"
#include "model/mesh.hpp"

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>

namespace srp {

struct RenderItem {
  const Mesh* mesh = nullptr;
  Eigen::Isometry3f camera_from_object = Eigen::Isometry3f::Identity();
  int32_t label = 0;
};

class DepthRenderer {
 public:
  virtual ~DepthRenderer() = default;
  virtual void render(const Camera& camera, const RenderItem* items, size_t count, float* depth,
                      int32_t* labels) = 0;
  static constexpr float near_plane = 0.01f;  // metres
  static constexpr float far_plane = 100.0f;  // metres
};

enum class RenderBackend { Cpu, OSMesa };

// threads: CPU backend only; 0 = all cores, 1 = the calling thread. Throws SRP_E_BACKEND when the
// backend cannot start (no OSMesa context).
std::unique_ptr<DepthRenderer> make_renderer(RenderBackend backend, int threads = 0);

}  // namespace srp
