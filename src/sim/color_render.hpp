// The colour image of a synthetic scene: per-vertex colours interpolated over each triangle,
// Lambert-shaded by the face normal under one directional light plus ambient, z-buffered. A small
// scalar rasterizer of its own (the depth renderer carries no colour); pixel centres and the
// top-left rule as in render/renderer.hpp, so silhouettes match the depth render.
// Also the table: a slab whose top (z = 0) is a two-tone checkerboard, so that the colour image
// has texture where a real table would.
#pragma once

#include <cstdint>

#include "core/camera.hpp"
#include "io/image_io.hpp"
#include "model/mesh.hpp"

#include <array>
#include <vector>

namespace srp::sim {

struct ColorItem {
  const Mesh* mesh = nullptr;
  Eigen::Isometry3d camera_from_object = Eigen::Isometry3d::Identity();
  std::array<uint8_t, 3> color{180, 180, 180};  // used when the mesh has no vertex colours
};

struct Lighting {
  Eigen::Vector3d towards_light{0.3, -0.8, -0.5};  // camera frame (normalised on use)
  double ambient = 0.35;
  std::array<uint8_t, 3> background{40, 40, 48};
};

RgbImage render_color(const Camera& camera, const std::vector<ColorItem>& items, const Lighting& lighting = {});

// The table slab: top face z = 0 of 2*half_x by 2*half_y metres, `thickness` deep, checkerboard
// squares of `square` metres, closed and outward-facing.
Mesh make_table_mesh(double half_x, double half_y, double thickness = 0.03, double square = 0.05);

}  // namespace srp::sim
