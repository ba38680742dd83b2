// The scene refinement (see scene_refinement.hpp).
#include "perceive/scene_refinement.hpp"

#include "core/error.hpp"
#include "core/thread_pool.hpp"
#include "model/catalog.hpp"
#include "perceive/pose_moves.hpp"
#include "perceive/pose_scorer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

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

// One start of the compass search and where it has got to.
struct Search {
  PoseParticle pose;
  double cost;
  double step_t, step_r;
  int rounds;
  bool converged;
};

// Buffers reused over the objects and sweeps of one refine_scene call.
struct RefineBuffers {
  std::vector<RenderItem> others;
  std::vector<PoseParticle> tries;
  std::vector<double> try_costs;
  std::vector<PoseParticle> resting;
  std::vector<double> resting_costs;
  std::vector<size_t> order;
  std::vector<Search> searches;
};

// Every object but objects[k] as the background, at the fine LOD.
void background_without(const Catalog& catalog, const std::vector<SceneObject>& objects, size_t k, int lod,
                        std::vector<RenderItem>& others) {
  others.clear();
  for (size_t i = 0; i < objects.size(); ++i)
    if (i != k) {
      RenderItem item;
      item.mesh = &catalog.find(objects[i].object_id)->mesh_at_lod(lod);
      item.camera_from_object = objects[i].camera_from_object.cast<float>();
      item.label = int32_t(others.size());
      others.push_back(item);
    }
}

// The refinement of one object against the others: its starts, then the compass search from each.
class ObjectRefiner {
 public:
  ObjectRefiner(const DepthImage& depth, const Camera& camera, const ObjectModel& model, const Box& box,
                const FilterSettings& s, const RefinementSettings& rs, ThreadPool& pool,
                std::vector<FilterScratch>& scratch, RefineBuffers& buf)
      : camera_(camera), model_(model), mesh_(model.mesh_at_lod(s.fine_lod)), box_(box), s_(s), rs_(rs), pool_(pool),
        scratch_(scratch), buf_(buf), table_support_(table_support_for(s, mesh_)),
        scorer_(depth, camera, buf.others, s, table_support_, scratch),
        // At least the filter's fine resolution (as the turn check): roi_side 4096 samples 1:1.
        level_(scorer_.make_level(grow_box(box, rs.margin, depth.width, depth.height), box, std::max(rs.side, s.roi_side), mesh_)),
        moves_(pose_moves_for(s, model.bbox.center())),
        step_t0_(rs.step_t * (model.diameter > 0 ? model.diameter : model.bbox.sizes().norm())),
        n_tries_(size_t(2 * moves_.step_count())) {
    buf_.tries.resize(n_tries_);
    buf_.try_costs.resize(n_tries_);
  }

  // Re-fits `given`; returns the pose with the lowest d of all searches (the given pose when none
  // lowers its d) and whether it improved.
  std::pair<PoseParticle, bool> refine(const PoseParticle& given, const IterationHook& hook) {
    const double given_cost = scorer_.cost(level_, given, scratch_[0]);
    std::vector<Search>& searches = buf_.searches;
    searches.assign(1, {given, given_cost, step_t0_, rs_.step_r, 0, false});
    if (!s_.three_dof && rs_.half_turn_ratio > 0) add_half_turns(given, given_cost);
    if (!s_.three_dof && s_.table_background && rs_.resting_yaw_steps > 0 && rs_.resting_kept > 0) add_resting();
    const bool six_dof_turns =
        !s_.three_dof && s_.table_background && rs_.six_dof_yaw_ratio > 0 && model_.symmetry != Symmetry::Continuous;
    if ((s_.three_dof || six_dof_turns) && rs_.yaw_turns > 1) add_yaw_turns(given, given_cost);

    // With more starts than `finalists`, all get screen_rounds rounds first and only the finalists
    // with the lowest d go on (the others' steps would be spent in worse optima).
    const size_t finalists = size_t(std::max(1, rs_.finalists));
    if (searches.size() > finalists) {
      for (Search& sr : searches) run(sr, rs_.screen_rounds, hook);
      // Stable: ties keep the earlier start (the given pose first).
      std::stable_sort(searches.begin(), searches.end(), [](const Search& a, const Search& b) { return a.cost < b.cost; });
      searches.resize(finalists);
    }
    PoseParticle chosen = given;
    double chosen_cost = given_cost;
    for (Search& sr : searches) {
      run(sr, rs_.rounds, hook);
      if (sr.cost < chosen_cost) chosen = sr.pose, chosen_cost = sr.cost;
    }
    return {chosen, chosen_cost < given_cost};
  }

 private:
  // Those of the pose's half-turns about its box centre (object x, y, z) that d finds nearly as
  // good as the pose.
  void add_half_turns(const PoseParticle& given, double given_cost) {
    for (int axis = 0; axis < 3; ++axis) {
      const PoseParticle f = moves_.half_turn(given, axis);
      const double fc = scorer_.cost(level_, f, scratch_[0]);
      if (fc <= rs_.half_turn_ratio * given_cost) buf_.searches.push_back({f, fc, step_t0_, rs_.step_r, 0, false});
    }
  }

  // Resting on the table, each face down: only the resting_kept with the lowest d start a search
  // (a tray whose filter never drew it flat: its walls line up only there).
  void add_resting() {
    std::vector<PoseParticle>& resting = buf_.resting;
    std::vector<double>& resting_costs = buf_.resting_costs;
    std::vector<size_t>& order = buf_.order;
    resting_poses(camera_, s_.camera_from_table, model_.bbox, box_, rs_.resting_yaw_steps, resting);
    resting_costs.resize(resting.size());
    pool_.parallel_for(resting.size(), 1, [&](size_t b, size_t e, int slot) {
      for (size_t i = b; i < e; ++i) resting_costs[i] = scorer_.cost(level_, resting[i], scratch_[size_t(slot)]);
    });
    order.resize(resting.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    const size_t kept = std::min(order.size(), size_t(rs_.resting_kept));
    std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(kept), order.end(), [&](size_t a, size_t b) {
      return resting_costs[a] < resting_costs[b] || (resting_costs[a] == resting_costs[b] && a < b);
    });
    for (size_t i = 0; i < kept; ++i)
      buf_.searches.push_back({resting[order[i]], resting_costs[order[i]], step_t0_, rs_.step_r, 0, false});
  }

  // Turns about the vertical through the surface centroid, near a mug's body axis: turned about
  // its box centre, the body itself would move by a centimetre or two. 6-DoF: the table normal,
  // and only the turns d finds nearly as good (a mug's all are; a box's side-on turns are not),
  // none for a body of revolution.
  void add_yaw_turns(const PoseParticle& given, double given_cost) {
    std::vector<Search>& searches = buf_.searches;
    PoseMoves about_body = moves_;
    about_body.three_dof = true;
    about_body.free_height = false;
    about_body.pivot = mesh_.surface_centroid();
    const size_t first = searches.size();
    for (int t = 1; t < rs_.yaw_turns; ++t)
      searches.push_back({about_body.step(given, 2, 2 * kPi * t / rs_.yaw_turns), 0, step_t0_, rs_.step_r, 0, false});
    pool_.parallel_for(searches.size() - first, 1, [&](size_t b, size_t e, int slot) {
      for (size_t i = first + b; i < first + e; ++i) searches[i].cost = scorer_.cost(level_, searches[i].pose, scratch_[size_t(slot)]);
    });
    if (!s_.three_dof)
      searches.erase(std::remove_if(searches.begin() + std::ptrdiff_t(first), searches.end(),
                                    [&](const Search& sr) { return sr.cost > rs_.six_dof_yaw_ratio * given_cost; }),
                     searches.end());
  }

  // The compass search from one start until round `until_round`: a step forwards and backwards
  // along each coordinate per round, the best try taken when it lowers d; the steps grow after a
  // move and shrink after none.
  void run(Search& sr, int until_round, const IterationHook& hook) {
    std::vector<PoseParticle>& tries = buf_.tries;
    std::vector<double>& try_costs = buf_.try_costs;
    for (; sr.rounds < until_round && !sr.converged; ++sr.rounds) {
      if (hook) hook();
      pool_.parallel_for(n_tries_, 1, [&](size_t b, size_t e, int slot) {
        for (size_t j = b; j < e; ++j) {
          const int index = int(j / 2);
          tries[j] = moves_.step(sr.pose, index, (j % 2 ? -1.0 : 1.0) * (moves_.step_turns(index) ? sr.step_r : sr.step_t));
          try_costs[j] = scorer_.cost(level_, tries[j], scratch_[size_t(slot)]);
        }
      });
      const size_t jb = size_t(std::min_element(try_costs.begin(), try_costs.end()) - try_costs.begin());
      const bool moved = try_costs[jb] < sr.cost;
      if (moved) sr.pose = tries[jb], sr.cost = try_costs[jb];
      const double f = moved ? rs_.expand : rs_.contract;
      sr.step_t = std::min(sr.step_t * f, rs_.max_step * step_t0_);  // far moves, but not across the scene
      sr.step_r = std::min(sr.step_r * f, rs_.max_step * rs_.step_r);
      sr.converged = !moved && sr.step_t < rs_.min_step * step_t0_;
    }
  }

  const Camera& camera_;
  const ObjectModel& model_;
  const Mesh& mesh_;
  const Box& box_;
  const FilterSettings& s_;
  const RefinementSettings& rs_;
  ThreadPool& pool_;
  std::vector<FilterScratch>& scratch_;
  RefineBuffers& buf_;
  const TableSupport table_support_;
  PoseScorer scorer_;
  const ScoringLevel level_;
  const PoseMoves moves_;
  const double step_t0_;
  const size_t n_tries_;
};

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
  RefineBuffers buf;
  buf.others.reserve(objects.size());
  int improved = 0;
  for (int sweep = 0; sweep < rs.sweeps; ++sweep)
    for (size_t k = 0; k < objects.size(); ++k) {
      const ObjectModel& model = *catalog.find(objects[k].object_id);
      background_without(catalog, objects, k, s.fine_lod, buf.others);
      ObjectRefiner refiner(depth, camera, model, candidates[size_t(hypothesis[k])].box, s, rs, pool, scratch, buf);
      const auto [chosen, better] = refiner.refine(to_particle(objects[k].camera_from_object), hook);
      if (better) ++improved;
      objects[k].camera_from_object = to_pose(chosen);
    }
  return improved;
}

}  // namespace srp
