// The scene refinement (see scene_refinement.hpp).
#include "perceive/scene_refinement.hpp"

#include "core/error.hpp"
#include "core/thread_pool.hpp"
#include "model/catalog.hpp"
#include "perceive/pose_moves.hpp"
#include "perceive/pose_scorer.hpp"

#include <algorithm>

namespace srp {

int refine_scene(const DepthImage& depth, const Camera& camera, const Catalog& catalog,
                 const std::vector<Candidate>& candidates, const Hypothesis& hypothesis,
                 std::vector<SceneObject>& objects, const FilterSettings& s, const RefinementSettings& rs, ThreadPool& pool,
                 std::vector<FilterScratch>& scratch, const IterationHook& hook) {
  if (objects.size() != hypothesis.size()) fail(SRP_E_INTERNAL, "refine_scene: one object per hypothesis candidate expected");
  if (scratch.size() < size_t(pool.size())) fail(SRP_E_INTERNAL, "refine_scene: scratch smaller than the pool");
  if (rs.sweeps <= 0 || rs.rounds <= 0) return 0;
  std::vector<RenderItem> others;
  others.reserve(objects.size());
  std::vector<PoseParticle> tries;
  std::vector<double> try_costs;
  int improved = 0;
  for (int sweep = 0; sweep < rs.sweeps; ++sweep)
    for (size_t k = 0; k < objects.size(); ++k) {
      const ObjectModel& model = *catalog.find(objects[k].object_id);
      const Mesh& mesh = model.mesh_at_lod(s.fine_lod);
      others.clear();
      for (size_t i = 0; i < objects.size(); ++i)
        if (i != k) {
          RenderItem item;
          item.mesh = &catalog.find(objects[i].object_id)->mesh_at_lod(s.fine_lod);
          item.camera_from_object = objects[i].camera_from_object.cast<float>();
          item.label = int32_t(others.size());
          others.push_back(item);
        }
      const TableSupport table_support = table_support_for(s, mesh);
      PoseScorer scorer(depth, camera, others, s, table_support, scratch);
      const Box& box = candidates[size_t(hypothesis[k])].box;
      // At least the filter's fine resolution (as the turn check): roi_side 4096 samples 1:1.
      const ScoringLevel level =
          scorer.make_level(grow_box(box, rs.margin, depth.width, depth.height), box, std::max(rs.side, s.roi_side), mesh);
      const PoseMoves moves = pose_moves_for(s, model.bbox.center());
      const double diameter = model.diameter > 0 ? model.diameter : model.bbox.sizes().norm();
      const int n_steps = moves.step_count();
      const size_t n_tries = size_t(2 * n_steps);
      tries.resize(n_tries);
      try_costs.resize(n_tries);

      // The starts: the given pose and those of its half-turns about its box centre (object x, y,
      // z) that d finds nearly as good; each gets the search, the lowest d wins.
      const PoseParticle given = to_particle(objects[k].camera_from_object);
      const double given_cost = scorer.cost(level, given, scratch[0]);
      std::vector<PoseParticle> starts{given};
      std::vector<double> start_costs{given_cost};
      if (!s.three_dof && rs.half_turn_ratio > 0) {
        for (int axis = 0; axis < 3; ++axis) {
          const PoseParticle f = moves.half_turn(given, axis);
          const double fc = scorer.cost(level, f, scratch[0]);
          if (fc <= rs.half_turn_ratio * given_cost) starts.push_back(f), start_costs.push_back(fc);
        }
      }
      PoseParticle chosen = given;
      double chosen_cost = given_cost;
      for (size_t st = 0; st < starts.size(); ++st) {
        PoseParticle current = starts[st];
        double current_cost = start_costs[st];
        double step_t = rs.step_t * diameter, step_r = rs.step_r;
        for (int round = 0; round < rs.rounds; ++round) {
          if (hook) hook();
          // Compass search: a step forwards and backwards along each coordinate.
          pool.parallel_for(n_tries, 1, [&](size_t b, size_t e, int slot) {
            for (size_t j = b; j < e; ++j) {
              const int index = int(j / 2);
              tries[j] = moves.step(current, index, (j % 2 ? -1.0 : 1.0) * (moves.step_turns(index) ? step_r : step_t));
              try_costs[j] = scorer.cost(level, tries[j], scratch[size_t(slot)]);
            }
          });
          const size_t jb = size_t(std::min_element(try_costs.begin(), try_costs.end()) - try_costs.begin());
          const bool moved = try_costs[jb] < current_cost;
          if (moved) current = tries[jb], current_cost = try_costs[jb];
          const double f = moved ? rs.expand : rs.contract;
          step_t = std::min(step_t * f, rs.max_step * rs.step_t * diameter);  // far moves, but not across the scene
          step_r = std::min(step_r * f, rs.max_step * rs.step_r);
          if (!moved && step_t < rs.min_step * rs.step_t * diameter) break;  // converged
        }
        if (current_cost < chosen_cost) chosen = current, chosen_cost = current_cost;
      }
      if (chosen_cost < given_cost) ++improved;
      objects[k].camera_from_object = to_pose(chosen);
    }
  return improved;
}

}  // namespace srp
