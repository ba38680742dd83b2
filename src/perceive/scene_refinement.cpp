// The scene refinement (see scene_refinement.hpp).
#include "perceive/scene_refinement.hpp"

#include "core/error.hpp"
#include "core/thread_pool.hpp"
#include "model/catalog.hpp"
#include "perceive/pose_moves.hpp"
#include "perceive/pose_scorer.hpp"

#include <algorithm>
#include <cmath>

namespace srp {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The object resting on the table on each face of its box (object axis +-x, +-y, +-z down), turned
// about the table normal in `yaw_steps` steps, its box centre on the ray through the detection
// box's centre at the height where its lowest point touches the table. Empty when that ray runs
// along the table; a face whose centre would lie behind the camera is left out.
void resting_poses(const Camera& camera, const Pose& camera_from_table, const Eigen::AlignedBox3d& bbox, const Box& box,
                   int yaw_steps, std::vector<PoseParticle>& out) {
  out.clear();
  const Eigen::Vector3d n = camera_from_table.linear().col(2);  // table normal, camera frame
  const Eigen::Vector3d ray((box.x + 0.5 * box.w - camera.cx) / camera.fx, (box.y + 0.5 * box.h - camera.cy) / camera.fy, 1.0);
  if (std::abs(n.dot(ray)) < 1e-6) return;
  const Eigen::Quaterniond table_q(camera_from_table.linear());
  const Eigen::Vector3d centre = bbox.center(), half = 0.5 * bbox.sizes();
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const Eigen::Vector3d down = (face % 2 ? -1.0 : 1.0) * Eigen::Vector3d::Unit(axis);  // object frame
    // Table frame: that face's direction points down; its box centre then sits half the box's size
    // along that axis above the table.
    const Eigen::Quaterniond face_q = Eigen::Quaterniond::FromTwoVectors(down, -Eigen::Vector3d::UnitZ());
    const double lambda = (n.dot(camera_from_table.translation()) + half[axis]) / n.dot(ray);
    if (!(lambda > 0)) continue;
    const Eigen::Vector3d at = lambda * ray;
    for (int k = 0; k < yaw_steps; ++k) {
      PoseParticle p;
      p.q = (table_q * Eigen::Quaterniond(Eigen::AngleAxisd(2 * kPi * k / yaw_steps, Eigen::Vector3d::UnitZ())) * face_q).normalized();
      p.t = at - p.q * centre;
      out.push_back(p);
    }
  }
}

}  // namespace

int refinement_round_bound(const RefinementSettings& rs, bool three_dof) {
  // 6-DoF: the pose, its half-turns, the yaw turns, the kept resting poses (at most).
  const int turns = std::max(0, rs.yaw_turns - 1);
  const int starts = three_dof ? 1 + turns
                               : 1 + (rs.half_turn_ratio > 0 ? 3 : 0) + (rs.six_dof_yaw_ratio > 0 ? turns : 0) +
                                     (rs.resting_yaw_steps > 0 ? std::max(0, rs.resting_kept) : 0);
  const int finalists = std::max(1, rs.finalists);
  return starts > finalists ? starts * rs.screen_rounds + finalists * std::max(0, rs.rounds - rs.screen_rounds)
                            : starts * rs.rounds;
}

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
  std::vector<PoseParticle> resting;
  std::vector<double> resting_costs;
  std::vector<size_t> order;
  struct Search {
    PoseParticle pose;
    double cost;
    double step_t, step_r;
    int rounds;
    bool converged;
  };
  std::vector<Search> searches;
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
      const size_t n_tries = size_t(2 * moves.step_count());
      tries.resize(n_tries);
      try_costs.resize(n_tries);

      // The starts: the given pose and those of its half-turns about its box centre (object x, y,
      // z) that d finds nearly as good; each gets the search, the lowest d wins.
      const PoseParticle given = to_particle(objects[k].camera_from_object);
      const double given_cost = scorer.cost(level, given, scratch[0]);
      const double step_t0 = rs.step_t * diameter;
      searches.assign(1, {given, given_cost, step_t0, rs.step_r, 0, false});
      if (!s.three_dof && rs.half_turn_ratio > 0) {
        for (int axis = 0; axis < 3; ++axis) {
          const PoseParticle f = moves.half_turn(given, axis);
          const double fc = scorer.cost(level, f, scratch[0]);
          if (fc <= rs.half_turn_ratio * given_cost) searches.push_back({f, fc, step_t0, rs.step_r, 0, false});
        }
      }
      if (!s.three_dof && s.table_background && rs.resting_yaw_steps > 0 && rs.resting_kept > 0) {
        // Resting on the table, each face down: only the resting_kept with the lowest d start a
        // search (a tray whose filter never drew it flat: its walls line up only there).
        resting_poses(camera, s.camera_from_table, model.bbox, box, rs.resting_yaw_steps, resting);
        resting_costs.resize(resting.size());
        pool.parallel_for(resting.size(), 1, [&](size_t b, size_t e, int slot) {
          for (size_t i = b; i < e; ++i) resting_costs[i] = scorer.cost(level, resting[i], scratch[size_t(slot)]);
        });
        order.resize(resting.size());
        for (size_t i = 0; i < order.size(); ++i) order[i] = i;
        const size_t kept = std::min(order.size(), size_t(rs.resting_kept));
        std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(kept), order.end(), [&](size_t a, size_t b) {
          return resting_costs[a] < resting_costs[b] || (resting_costs[a] == resting_costs[b] && a < b);
        });
        for (size_t i = 0; i < kept; ++i)
          searches.push_back({resting[order[i]], resting_costs[order[i]], step_t0, rs.step_r, 0, false});
      }
      const bool six_dof_turns = !s.three_dof && s.table_background && rs.six_dof_yaw_ratio > 0 && model.symmetry != Symmetry::Continuous;
      if ((s.three_dof || six_dof_turns) && rs.yaw_turns > 1) {
        // About the vertical through the surface centroid, near a mug's body axis: turned about
        // its box centre, the body itself would move by a centimetre or two. 6-DoF: the table
        // normal, and only the turns d finds nearly as good (a mug's all are; a box's side-on
        // turns are not), none for a body of revolution.
        PoseMoves about_body = moves;
        about_body.three_dof = true;
        about_body.free_height = false;
        about_body.pivot = mesh.surface_centroid();
        const size_t first = searches.size();
        for (int t = 1; t < rs.yaw_turns; ++t)
          searches.push_back({about_body.step(given, 2, 2 * kPi * t / rs.yaw_turns), 0, step_t0, rs.step_r, 0, false});
        pool.parallel_for(searches.size() - first, 1, [&](size_t b, size_t e, int slot) {
          for (size_t i = first + b; i < first + e; ++i) searches[i].cost = scorer.cost(level, searches[i].pose, scratch[size_t(slot)]);
        });
        if (!s.three_dof)
          searches.erase(std::remove_if(searches.begin() + std::ptrdiff_t(first), searches.end(),
                                        [&](const Search& sr) { return sr.cost > rs.six_dof_yaw_ratio * given_cost; }),
                         searches.end());
      }

      // Compass search from each start: a step forwards and backwards along each coordinate per
      // round. With more starts than `finalists`, all get screen_rounds rounds first and only the
      // finalists with the lowest d go on (the others' steps would be spent in worse optima).
      auto run = [&](Search& sr, int until_round) {
        for (; sr.rounds < until_round && !sr.converged; ++sr.rounds) {
          if (hook) hook();
          pool.parallel_for(n_tries, 1, [&](size_t b, size_t e, int slot) {
            for (size_t j = b; j < e; ++j) {
              const int index = int(j / 2);
              tries[j] = moves.step(sr.pose, index, (j % 2 ? -1.0 : 1.0) * (moves.step_turns(index) ? sr.step_r : sr.step_t));
              try_costs[j] = scorer.cost(level, tries[j], scratch[size_t(slot)]);
            }
          });
          const size_t jb = size_t(std::min_element(try_costs.begin(), try_costs.end()) - try_costs.begin());
          const bool moved = try_costs[jb] < sr.cost;
          if (moved) sr.pose = tries[jb], sr.cost = try_costs[jb];
          const double f = moved ? rs.expand : rs.contract;
          sr.step_t = std::min(sr.step_t * f, rs.max_step * step_t0);  // far moves, but not across the scene
          sr.step_r = std::min(sr.step_r * f, rs.max_step * rs.step_r);
          sr.converged = !moved && sr.step_t < rs.min_step * step_t0;
        }
      };
      const size_t finalists = size_t(std::max(1, rs.finalists));
      if (searches.size() > finalists) {
        for (Search& sr : searches) run(sr, rs.screen_rounds);
        // Stable: ties keep the earlier start (the given pose first).
        std::stable_sort(searches.begin(), searches.end(), [](const Search& a, const Search& b) { return a.cost < b.cost; });
        searches.resize(finalists);
      }
      PoseParticle chosen = given;
      double chosen_cost = given_cost;
      for (Search& sr : searches) {
        run(sr, rs.rounds);
        if (sr.cost < chosen_cost) chosen = sr.pose, chosen_cost = sr.cost;
      }
      if (chosen_cost < given_cost) ++improved;
      objects[k].camera_from_object = to_pose(chosen);
    }
  return improved;
}

}  // namespace srp
