// The "near" relation through virtual objects (paper: has(q^i, q^v), in(q^v, q^j)). Rule, applied
// to every pair of objects not in the same support chain (neither stacked on/in the other, directly
// or through others):
//  - parent p has a catalog ProximityRegion (and use_regions): near(p, c) iff c's centroid lies in
//    the region (cylinder or box, in p's frame);
//  - otherwise near(p, c) iff the table-plane distance of the centroids < distance_factor (r_p + r_c),
//    r = footprint radii; the pair then gets one direction only: the larger footprint is the parent;
//  - pairs declared by the user, (parent id, child id), are near whatever the geometry says;
//  - one parent per child: a declared pair wins; else a candidate parent that carries another
//    candidate (the plate under the bowl) yields to it, and the nearest centroid wins.
#pragma once

#include "scene/scene_graph.hpp"

#include <utility>
#include <vector>

namespace srp::scene {

// Does c lie near p by the geometric part of the rule (region or distance), for instance indices?
bool near_by_geometry(const std::vector<ObjectGeometry>& geometry, int parent, int child, const NearRule& rule);

// (parent, child) instance pairs, deterministic order. `ancestors[i]` lists instance i's supporters
// up the chain (instance indices).
std::vector<std::pair<int, int>> near_pairs(const Scene& scene, const std::vector<ObjectGeometry>& geometry,
                                            const std::vector<std::vector<int>>& ancestors, const NearRule& rule);

}  // namespace srp::scene
