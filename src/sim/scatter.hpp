// Objects standing upright on the table at random, non-overlapping places: the cluttered start of
// a tray-setting task (the goal comes from a tray scene, the start scatters the same objects).
#pragma once

#include "model/catalog.hpp"
#include "sim/rng.hpp"
#include "sim/scene_gen.hpp"

#include <Eigen/Geometry>
#include <functional>
#include <vector>

namespace srp::sim {

// Each object upright (catalog z up) resting on the table (its lowest vertex at z = 0), random yaw,
// its bounding circle inside `region` (table x, y) and `gap` clear of the others' (largest objects
// placed first; the result follows object_ids' order, ids unique). Throws
// SRP_E_NO_SOLUTION when 200 draws cannot fit an object.
// `keep_clear`: objects already on the table (upright) that the scattered ones must also stay clear
// of, by their box footprints.
// `allowed` (optional): whether an object of footprint radius r may stand centred at (x, y) (the arm
// reaches it, a camera sees it); 400 draws then instead of 200.
// Largest horizontal distance of a vertex from the box centre's vertical axis (object upright).
double upright_footprint_radius(const ObjectModel& model);

std::vector<PlacedObject> scatter_upright(const Catalog& catalog, const std::vector<int>& object_ids,
                                          const Eigen::AlignedBox2d& region, Rng& rng, double gap = 0.02,
                                          const std::vector<PlacedObject>& keep_clear = {},
                                          const std::function<bool(const Eigen::Vector2d&, double)>& allowed = nullptr);

}  // namespace srp::sim
