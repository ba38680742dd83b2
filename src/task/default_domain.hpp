// The library's pick-and-place domain (PDDL, STRIPS + typing) over the scene-graph relations.
//
// Objects: `item`s (catalog objects), `virtual` proximity regions, and `level`s n0..nK that count
// (STRIPS has no numbers; counting through succ/zero facts is the classic encoding).
// Relations: (ontable x) — the scene graph's on(x, table); (on x y) — y convex; (in x c) — c
// concave, any number of items; (in v x) — item x lies in virtual region v, the paper's proximity
// encoding in(q^v, q^x) with (has p v) attaching v to parent p.
// Why counters: a container (tray, bowl) holds several items, and an item may only be picked when
// nothing is in it (load = 0) and nothing lies in its regions (anchors = 0): moving a parent would
// silently break every "near" relation to it, and STRIPS cannot delete an unknown set of facts.
// An item lies in at most one region at a time (`loose` = in none); each region is meant for one
// child, (region-for v x), so the counters stay small.
#pragma once

#include "task/strips.hpp"

#include <string>

namespace srp::task {

// The domain's PDDL text (what `srp plan --pddl DIR` writes as domain.pddl).
const std::string& default_domain_pddl();
// Parsed once; immutable.
const Domain& default_domain();

}  // namespace srp::task
