// The scene refinement of DIGEST: after a hypothesis's objects have been estimated in sequence,
// each one is looked at again with ALL the others in the background.
//
// Why: the sequence fixes only the objects before it. An object estimated before the one standing
// in front of it sees that occluder's pixels as unexplained, and a pose that covers some of them
// with its own surface wins (a YCB-V wood block estimated first settles a few centimetres towards
// the objects in front of it). With the other objects at their poses, d prefers the true pose
// again; with the table alone it does not. The paper's order (by detection confidence) stays; this
// is a local refinement on the same d, so it can only move an object to a pose the likelihood
// prefers.
//
// How: for each object in the hypothesis's order (a sweep; `sweeps` of them), its ROI is the
// detection box grown by `margin` (the turn check's wide ROI, the neighbours' parts included)
// sampled at `side` pixels, over a background of the table plane and every other object at its
// current pose (fine LOD). A compass search on d (plus the table-support prior): each round tries
// a step forwards and backwards along each coordinate (6-DoF: along and about the object's x, y,
// z, turns about its box centre; 3-DoF: table x, y and yaw, and the height when free), moves to
// the best try if it lowers d, and then scales the steps by `expand` (it moved) or `contract` (it
// did not). More starts: in 6-DoF those of the pose's half-turns about its box centre that d finds
// nearly as good (`half_turn_ratio`; a box or a block turned end over end is nearly the same
// shape); in 3-DoF the pose turned about the vertical through its surface centroid in steps of
// 360° / `yaw_turns` (a mug's yaw hangs on its thin handle: the yaws that hide it are a deep local
// optimum, and the true yaw's basin is a few degrees wide, so a turn starts there only on a fine
// grid, and only the search shows it: its d before the search is no better than the others');
// in 6-DoF with the table known, the same turns about the table normal for an object without a
// continuous symmetry, those whose d is within `six_dof_yaw_ratio` of the pose's (a mug's every
// turn: its body looks the same, and the true yaw's start, its handle not quite in place, can
// have about twice the d of the pose; a box turned side-on costs more), and the
// object resting on the table on each face of its box, its box centre on the ray through the
// detection box's centre, turned about the table normal in steps of 360° / `resting_yaw_steps`,
// of which the `resting_kept` with the lowest d start (a tray
// is 5 mm of floor and thin walls over the table: the filter's cloud, drawn over SO(3), rarely
// holds a pose flat enough to line its walls up, and a pose that leaves its box draws nothing and
// costs less than a near miss; laid flat at the box's centre its walls line up at the right yaw,
// and d shows it before any search).
// With more starts than `finalists`, each gets `screen_rounds` rounds and the finalists with the
// lowest d go on. The lowest d wins; the returned pose is never worse than the given one on that
// ROI and background.
//
// Deterministic: no random draws, each try is scored on its own, ties go to the first try; the
// result does not depend on the number of threads. Cancellation and the time budget are checked
// once per round through the hook.
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "core/scene.hpp"
#include "perceive/hypotheses.hpp"
#include "perceive/particle_filter.hpp"

#include <cstdint>
#include <vector>

namespace srp {

class Catalog;
class ThreadPool;

struct RefinementSettings {
  int sweeps = 1;           // passes over the objects; 0 = off
  int rounds = 40;          // compass-search rounds per object, start and sweep (at most)
  double step_t = 0.05;     // first translation step, as a fraction of the object's diameter
  double step_r = 0.1;      // first rotation step, radians
  double expand = 1.5;      // the steps after a round that moved ...
  double contract = 0.5;    // ... and after one that did not
  double max_step = 4;      // the steps stay within this many times the first ones
  double min_step = 1.0 / 32;  // a search ends when a round fails with steps below this many times the first
  double half_turn_ratio = 1.3;  // 6-DoF: half-turns with d <= this * the pose's d are searched too (0 = none)
  int yaw_turns = 36;       // 3-DoF: the pose turned by k * 360° / this about its body starts too (< 2: none)
  double six_dof_yaw_ratio = 2.0;  // 6-DoF with the table: those turns with d <= this * the pose's d (0: none)
  int resting_yaw_steps = 24;  // 6-DoF with the table: resting on each box face, turned in 360° / this steps ...
  int resting_kept = 4;        // ... the poses with the lowest d start too (0: none)
  int finalists = 4;        // with more starts than this, all get screen_rounds rounds and only
  int screen_rounds = 8;    // the finalists with the lowest d go on
  double margin = 0.3;      // the ROI: the detection box grown by this on each side
  int side = 128;           // ... sampled at max(this, FilterSettings::roi_side) px on its long side
};

// The most rounds one object's refinement can take in one sweep (for progress reporting).
int refinement_round_bound(const RefinementSettings& settings, bool three_dof);

// Refines objects[k], the estimate of candidates[hypothesis[k]], in place. `filter` supplies the
// likelihood, the table, the mode (3-DoF / free height), the fine LOD and the rendering path.
// scratch.size() >= pool.size(). Returns the number of moves accepted.
int refine_scene(const DepthImage& depth, const Camera& camera, const Catalog& catalog,
                 const std::vector<Candidate>& candidates, const Hypothesis& hypothesis,
                 std::vector<SceneObject>& objects, const FilterSettings& filter, const RefinementSettings& settings,
                 ThreadPool& pool, std::vector<FilterScratch>& scratch, const IterationHook& hook);

}  // namespace srp
