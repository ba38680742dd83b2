// Colour rendering of meshes: per-vertex colours interpolated over each triangle, Lambert-shaded
// by the face normal under one directional light plus ambient, z-buffered. A small scalar
// rasterizer of its own (the depth renderer carries no colour); pixel centres and the top-left rule
// as in render/renderer.hpp, so silhouettes match the depth render. Used for synthetic datasets
// (sim/) and for rendering detector templates (perceive/linemod_templates).
#pragma once

#include <cstdint>

#include "core/camera.hpp"
#include "io/image_io.hpp"  // RgbImage (io is render's peer layer)
#include "model/mesh.hpp"

#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace srp {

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

}  // namespace srp
