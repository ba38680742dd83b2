// The table of synthetic scenes: a slab whose top (z = 0) is a two-tone checkerboard, so that the
// colour image (render/color_render.hpp) has texture where a real table would.
#pragma once

#include "model/mesh.hpp"

namespace srp::sim {

// The table slab: top face z = 0 of 2*half_x by 2*half_y metres, `thickness` deep, checkerboard
// squares of `square` metres, closed and outward-facing.
Mesh make_table_mesh(double half_x, double half_y, double thickness = 0.03, double square = 0.05);

}  // namespace srp::sim
