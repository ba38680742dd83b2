// 2-D geometry in the table plane for the support heuristics: convex hulls of projected mesh
// vertices (the "projected region" of an object's bottom or top), convex-polygon intersection
// areas (the paper's overlap f(r_b, r_t)), areas and radii.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace srp::scene {

using Polygon = std::vector<Eigen::Vector2d>;  // convex, counter-clockwise

// Andrew's monotone chain; fewer than 3 distinct points give a degenerate (zero-area) polygon.
Polygon convex_hull(std::vector<Eigen::Vector2d> points);
double polygon_area(const Polygon& p);
// Area of the intersection of two convex CCW polygons (Sutherland-Hodgman clipping).
double intersection_area(const Polygon& a, const Polygon& b);
// Largest distance from `centre` to a vertex (0 for an empty polygon).
double polygon_radius(const Polygon& p, const Eigen::Vector2d& centre);

}  // namespace srp::scene
