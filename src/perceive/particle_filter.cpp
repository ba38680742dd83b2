// The per-object particle filter (see particle_filter.hpp for the algorithm and its guarantees).
#include "perceive/particle_filter.hpp"

#include "core/error.hpp"
#include "core/thread_pool.hpp"
#include "model/catalog.hpp"
#include "core/random.hpp"
#include "perceive/pose_moves.hpp"
#include "perceive/pose_scorer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <optional>
#include <tuple>
#include <utility>

namespace srp {

Box grow_box(const Box& box, double margin, int width, int height) {
  const int gx = int(std::ceil(box.w * margin)), gy = int(std::ceil(box.h * margin));
  const int x0 = std::max(0, box.x - gx), y0 = std::max(0, box.y - gy);
  const int x1 = std::min(width, box.x + box.w + gx), y1 = std::min(height, box.y + box.h + gy);
  return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// The valid observed points inside the detection box (at most ~4k, a regular subsample): the
// start positions are drawn from them. With no depth in the box, the box's rays at the frame's
// median depth stand in, so that a detection over a hole still gets particles.
std::vector<Eigen::Vector3d> observed_seeds(const DepthImage& depth, const Camera& camera, const Box& b) {
  std::vector<Eigen::Vector3d> seeds;
  const int step = std::max(1, int(std::sqrt(double(b.w) * b.h / 4096.0)));  // at most ~4k points
  for (int y = b.y; y < b.y + b.h; y += step)
    for (int x = b.x; x < b.x + b.w; x += step) {
      const float z = depth.at(x, y);
      if (z > 0 && std::isfinite(z)) seeds.push_back(camera.unproject(x, y, z));
    }
  if (seeds.empty()) {
    std::vector<float> zs;
    for (float z : depth.pixels)
      if (z > 0 && std::isfinite(z)) zs.push_back(z);
    if (zs.empty()) fail(SRP_E_INVALID_ARG, "depth: the image has no valid depth pixel");
    std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
    const double zm = zs[zs.size() / 2];
    for (int y = b.y; y < b.y + b.h; y += step)
      for (int x = b.x; x < b.x + b.w; x += step) seeds.push_back(camera.unproject(x, y, zm));
  }
  return seeds;
}

// The start particles of one filter: positions at observed points in the box, pushed back along
// their rays by up to half the object's size (the camera sees the front surface, the box centre
// lies behind it); orientations from the super-Fibonacci spiral (6-DoF) or upright on the table
// with a uniform yaw (3-DoF).
class StartSampler {
 public:
  StartSampler(std::vector<Eigen::Vector3d> seeds, const ObjectModel& model, const FilterSettings& s, size_t np,
               uint64_t stream_key)
      : seeds_(std::move(seeds)), model_(model), s_(s), np_(np), centre_(model.bbox.center()),
        push_max_((model.bbox.sizes() / 2).mean()), table_from_camera_(s.camera_from_table.inverse()),
        // One random turn of the whole spiral per filter keeps the start uniform in distribution.
        spiral_turn_(Rng(mix_seed(stream_key, 0x50F1B0ull)).rotation()) {}

  PoseParticle operator()(Rng& rng, size_t j) const {
    PoseParticle p;
    const Eigen::Vector3d& seed = seeds_[rng.below(seeds_.size())];
    const double push = rng.uniform(0.0, push_max_);
    if (!s_.three_dof) {
      p.q = spiral_rotation(j);
      const Eigen::Vector3d c = seed + seed.normalized() * push;  // box centre, pushed along the ray
      p.t = c - p.q * centre_;
      return p;
    }
    // Upright on the table: object z = table normal, yaw uniform, resting on the plane.
    const Eigen::Vector3d st = table_from_camera_ * seed, cam = table_from_camera_.translation();
    Eigen::Vector2d dir(st.x() - cam.x(), st.y() - cam.y());
    dir = dir.norm() > 1e-9 ? Eigen::Vector2d(dir.normalized()) : Eigen::Vector2d(1, 0);
    const double yaw = rng.uniform(0.0, 6.283185307179586);
    const Eigen::Matrix3d rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d rc = rz * centre_;
    Eigen::Vector3d tt(st.x() + dir.x() * push - rc.x(), st.y() + dir.y() * push - rc.y(), -model_.bbox.min().z());
    // Free height: the bottom anywhere between the table and the seen point.
    if (s_.free_height) tt.z() += rng.uniform(0.0, std::max(0.0, st.z()));
    Pose table_from_object = Pose::Identity();
    table_from_object.linear() = rz;
    table_from_object.translation() = tt;
    const Pose cfo = s_.camera_from_table * table_from_object;
    p.q = Eigen::Quaterniond(cfo.linear());
    p.t = cfo.translation();
    return p;
  }

 private:
  // Orientation j of np_ on a super-Fibonacci spiral over SO(3) (Alexa, CVPR 2022): the first
  // iteration's particles cover the orientations evenly, where independent uniform draws leave
  // gaps and clumps of about their own spacing.
  Eigen::Quaterniond spiral_rotation(size_t j) const {
    constexpr double kPhi = 1.4142135623730951, kPsi = 1.533751168755204288118041;  // sqrt(2); x^4 = x + 4
    const double t = (double(j) + 0.5) / double(np_);
    const double r = std::sqrt(t), rr = std::sqrt(1.0 - t);
    const double a = 2 * kPi * (double(j) + 0.5) / kPhi, b = 2 * kPi * (double(j) + 0.5) / kPsi;
    const Eigen::Quaterniond q(rr * std::cos(b), r * std::sin(a), r * std::cos(a), rr * std::sin(b));  // w, x, y, z
    return (spiral_turn_ * q).normalized();
  }

  std::vector<Eigen::Vector3d> seeds_;
  const ObjectModel& model_;
  const FilterSettings& s_;
  size_t np_;
  Eigen::Vector3d centre_;  // of the object's box, object frame
  double push_max_;
  Pose table_from_camera_;
  Eigen::Quaterniond spiral_turn_;
};

// Tempered weights: the largest lambda_t <= lambda whose effective sample size stays above
// ess_fraction * N (bisection), so that an early, wide spread of d cannot collapse the cloud onto
// a few particles while a converged cloud still gets the full selection pressure. w[j] in (0, 1]:
// the best particle's log-weight is subtracted.
void tempered_weights(const std::vector<double>& cost, size_t n, size_t jbest, double lambda, double ess_fraction,
                      std::vector<double>& w) {
  auto weights = [&](double lam) {
    double sum = 0, sum2 = 0;
    for (size_t j = 0; j < n; ++j) {
      const double wj = std::exp(-lam * (cost[j] - cost[jbest]));
      w[j] = wj;
      sum += wj;
      sum2 += wj * wj;
    }
    return sum * sum / sum2;
  };
  const double ess_min = ess_fraction * double(n);
  if (weights(lambda) < ess_min) {
    double lo = 0, hi = lambda;
    for (int b = 0; b < 24; ++b) {
      const double mid = 0.5 * (lo + hi);
      (weights(mid) < ess_min ? hi : lo) = mid;
    }
    weights(lo);
  }
}

// Systematic resampling: n_next parents from the n weighted particles, one uniform draw.
void systematic_resample(const std::vector<double>& w, size_t n, size_t n_next, Rng& rng, std::vector<uint32_t>& pick) {
  double wsum = 0;
  for (size_t j = 0; j < n; ++j) wsum += w[j];
  const double stepw = wsum / double(n_next);
  double u = rng.uniform() * stepw, acc = w[0];
  size_t k = 0;
  for (size_t j = 0; j < n_next; ++j) {
    while (u > acc && k + 1 < n) acc += w[++k];
    pick[j] = uint32_t(k);
    u += stepw;
  }
}

// One object's filter: the scoring levels, the iterations and the turn check share its state.
class ObjectFilter {
 public:
  ObjectFilter(const DepthImage& depth, const Camera& camera, const ObjectModel& model, const Candidate& candidate,
               const std::vector<RenderItem>& fixed, uint64_t stream_key, const FilterSettings& s, ThreadPool& pool,
               std::vector<FilterScratch>& scratch, const Box& roi)
      : depth_(depth), candidate_(candidate), stream_key_(stream_key), s_(s), pool_(pool), scratch_(scratch),
        np_(size_t(s.particles)),
        diameter_(model.diameter > 0 ? model.diameter : 2 * (model.bbox.sizes() / 2).norm()),
        fine_mesh_(model.mesh_at_lod(s.fine_lod)), table_support_(table_support_for(s, fine_mesh_)),
        start_(observed_seeds(depth, camera, candidate.box), model, s, np_, stream_key),
        moves_(pose_moves_for(s, model.bbox.center())),
        n_coarse_(std::clamp(int(std::floor(s.iterations * s.coarse_fraction)), 0, s.iterations - 1)),
        // Coarse-to-fine in the particle count too: the fine stage refines a cloud that the coarse
        // stage has already concentrated, so it may run fewer particles (resampled down at the switch).
        np_fine_(s.fine_particles > 0 ? std::min(np_, size_t(s.fine_particles)) : np_),
        scorer_(depth, camera, fixed, s, table_support_, scratch) {
    levels_[1] = scorer_.make_level(roi, candidate.box, s.roi_side, fine_mesh_);
    if (n_coarse_ > 0) levels_[0] = scorer_.make_level(roi, candidate.box, s.coarse_roi_side, model.mesh_at_lod(s.coarse_lod));
  }

  // The iterations: coarse (small ROI) then fine (full ROI). Returns the lowest-d particle of the
  // fine stage and its d (infinite when the fine stage saw no finite d).
  std::pair<PoseParticle, double> iterate(const IterationHook& hook) {
    const int n_iter = s_.iterations;
    std::vector<PoseParticle> cur(np_), parents(np_);
    std::vector<double> cost(np_), w(np_);
    std::vector<uint32_t> pick(np_);
    PoseParticle best_particle;
    double best_cost = INFINITY;
    const int flip_every = std::max(1, s_.iterations / 10);
    for (int it = 0; it < n_iter; ++it) {
      if (hook) hook();
      const ScoringLevel& lv = levels_[it < n_coarse_ ? 0 : 1];
      const size_t n = particles_at(it), n_next = particles_at(it + 1);
      const uint64_t it_key = mix_seed(stream_key_, uint64_t(it));
      draw_and_score(it, lv, n, it_key, parents, cur, cost);
      size_t jbest = 0;
      for (size_t j = 1; j < n; ++j)
        if (cost[j] < cost[jbest]) jbest = j;
      if (!s_.three_dof && it > 0 && it % flip_every == 0) flip_test(lv, cur[jbest], cost[jbest]);
      if (it >= n_coarse_ && cost[jbest] < best_cost) {
        best_cost = cost[jbest];
        best_particle = cur[jbest];
      }
      if (it + 1 == n_iter) break;
      tempered_weights(cost, n, jbest, s_.lambda, s_.ess_fraction, w);
      Rng rr(mix_seed(it_key, 0xFFFFFFFFull + np_));
      systematic_resample(w, n, n_next, rr, pick);
      for (size_t j = 0; j < n_next; ++j) parents[j] = cur[pick[j]];
    }
    return {best_particle, best_cost};
  }

  // The turn check (6-DoF): `best` against its turns about the object's axes, judged on a wider ROI
  // (particle_filter.hpp). Returns the chosen pose and its d on the fine level.
  std::pair<PoseParticle, double> turn_check(const PoseParticle& best, double best_cost) {
    const Box wide_roi = grow_box(candidate_.box, s_.turn_check_margin, depth_.width, depth_.height);
    const ScoringLevel wide = scorer_.make_level(wide_roi, candidate_.box, std::max(s_.turn_check_side, s_.roi_side), fine_mesh_);
    std::vector<PoseParticle> turned;
    std::vector<double> turned_cost;
    score_turns(best, turned, turned_cost);
    // The most promising turns (lowest d on the fine level) get a greedy local search there; then
    // each is judged with the best pose on the wide ROI.
    const size_t n_turns = turned.size();
    std::vector<size_t> order(n_turns);
    std::iota(order.begin(), order.end(), size_t(0));
    const size_t keep = std::min(n_turns, size_t(std::max(0, s_.turn_check_refined)));
    std::partial_sort(order.begin(), order.begin() + long(keep), order.end(),
                      [&](size_t a, size_t b) { return turned_cost[a] < turned_cost[b] || (turned_cost[a] == turned_cost[b] && a < b); });
    PoseParticle chosen = best;
    double chosen_wide = scorer_.cost(wide, best, scratch_[0]), chosen_fine = best_cost;
    for (size_t r = 0; r < keep; ++r) {
      PoseParticle f = turned[order[r]];
      double fc = turned_cost[order[r]];
      local_search(order[r], f, fc);
      const double wc = scorer_.cost(wide, f, scratch_[0]);
      if (wc < chosen_wide) chosen = f, chosen_wide = wc, chosen_fine = fc;
    }
    return {chosen, chosen_fine};
  }

 private:
  size_t particles_at(int it) const { return it < n_coarse_ ? np_ : np_fine_; }

  // Iteration it's particles, drawn in parallel: the start particles at it == 0, else each parent
  // diffused with the annealed sigmas; each scored at level lv.
  void draw_and_score(int it, const ScoringLevel& lv, size_t n, uint64_t it_key, const std::vector<PoseParticle>& parents,
                      std::vector<PoseParticle>& cur, std::vector<double>& cost) {
    const int n_iter = s_.iterations;
    const size_t grain = std::max<size_t>(8, n / size_t(4 * pool_.size()) + 1);
    const double a = n_iter > 1 ? double(it) / double(n_iter - 1) : 1.0;
    const double sig_t = diameter_ * s_.sigma_t_start * std::pow(s_.sigma_t_end / s_.sigma_t_start, a);
    const double sig_r = s_.sigma_r_start * std::pow(s_.sigma_r_end / s_.sigma_r_start, a);
    pool_.parallel_for(n, grain, [&](size_t b, size_t e, int slot) {
      FilterScratch& sc = scratch_[size_t(slot)];
      for (size_t j = b; j < e; ++j) {
        Rng rng(mix_seed(it_key, j));
        cur[j] = it == 0 ? start_(rng, j) : moves_.diffuse(parents[j], rng, sig_t, sig_r);
        cost[j] = scorer_.cost(lv, cur[j], sc);
      }
    });
  }

  // The 6-DoF flip test: depth seen from one side leaves the half-turns about the object's axes (a
  // cup upside down, a box back to front) as deep local optima that diffusion rarely crosses. The
  // best particle's three half-turns about its box centre are scored, and a better one takes its
  // place (and so the resampling).
  void flip_test(const ScoringLevel& lv, PoseParticle& best, double& best_cost) {
    for (int axis = 0; axis < 3; ++axis) {
      const PoseParticle f = moves_.half_turn(best, axis);
      const double fc = scorer_.cost(lv, f, scratch_[0]);
      if (fc < best_cost) best = f, best_cost = fc;
    }
  }

  // The centroid of the points a pose shows in the fine ROI (its object drawn alone).
  std::optional<Eigen::Vector3d> shown_centroid(const PoseParticle& p, FilterScratch& sc) const {
    const RoiView& v = levels_[1].view;
    std::fill(sc.depth.begin(), sc.depth.begin() + long(v.size()), 0.f);
    RenderItem item;
    item.mesh = &fine_mesh_;
    item.camera_from_object = to_pose(p).cast<float>();
    sc.rasterizer.rasterize(v.camera, &item, 1, sc.depth.data(), nullptr);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    size_t n = 0;
    for (int y = 0; y < v.camera.height; ++y)
      for (int x = 0; x < v.camera.width; ++x) {
        const float z = sc.depth[size_t(y) * size_t(v.camera.width) + size_t(x)];
        if (z > 0) sum += v.camera.unproject(x + 0.5, y + 0.5, z), ++n;
      }
    if (n == 0) return std::nullopt;
    return Eigen::Vector3d(sum / double(n));
  }

  // The turns of `best` about its x, y and z axes in 360° / turn_check_steps steps and their d on
  // the fine level. Each turn is about the surface's centroid (on a curved object, a banana, the
  // box centre lies off the body), then shifted so that it shows its surface where the best pose
  // shows its own.
  void score_turns(const PoseParticle& best, std::vector<PoseParticle>& turned, std::vector<double>& turned_cost) {
    const Eigen::Vector3d pivot = fine_mesh_.surface_centroid();
    const Eigen::Vector3d c = best.t + best.q * pivot;
    const std::optional<Eigen::Vector3d> best_shown = shown_centroid(best, scratch_[0]);
    const int steps = std::max(2, s_.turn_check_steps);
    const size_t n_turns = 3 * size_t(steps - 1);
    turned.assign(n_turns, PoseParticle());
    turned_cost.assign(n_turns, 0.0);
    pool_.parallel_for(n_turns, 1, [&](size_t b, size_t e, int slot) {
      FilterScratch& sc = scratch_[size_t(slot)];
      for (size_t k = b; k < e; ++k) {
        const int axis = int(k) / (steps - 1), step = int(k) % (steps - 1) + 1;
        PoseParticle& f = turned[k];
        f.q = (best.q * Eigen::Quaterniond(Eigen::AngleAxisd(2 * kPi * step / steps, Eigen::Vector3d::Unit(axis))))
                  .normalized();
        f.t = c - f.q * pivot;
        for (int pass = 0; pass < 2 && best_shown; ++pass)
          if (const auto shown = shown_centroid(f, sc)) f.t += *best_shown - *shown;
        turned_cost[k] = scorer_.cost(levels_[1], f, sc);
      }
    });
  }

  // The greedy local search of one turn (index `turn`) on the fine level: rounds of diffused
  // copies, sigmas x0.6 per round, the best copy taken when it lowers d.
  void local_search(size_t turn, PoseParticle& f, double& fc) {
    std::vector<PoseParticle> draws(size_t(std::max(1, s_.turn_check_draws)));
    std::vector<double> draw_costs(draws.size());
    const uint64_t check_key = mix_seed(stream_key_, 0x7C4Eull);
    for (int round = 0; round < s_.turn_check_rounds; ++round) {
      const double shrink = std::pow(0.6, round);
      const uint64_t round_key = mix_seed(check_key, uint64_t(turn) * 64 + uint64_t(round));
      pool_.parallel_for(draws.size(), 1, [&](size_t b, size_t e, int slot) {
        for (size_t j = b; j < e; ++j) {
          Rng rng(mix_seed(round_key, j));
          draws[j] = moves_.diffuse(f, rng, diameter_ * s_.turn_check_sigma_t * shrink, s_.turn_check_sigma_r * shrink);
          draw_costs[j] = scorer_.cost(levels_[1], draws[j], scratch_[size_t(slot)]);
        }
      });
      const size_t jb = size_t(std::min_element(draw_costs.begin(), draw_costs.end()) - draw_costs.begin());
      if (draw_costs[jb] < fc) f = draws[jb], fc = draw_costs[jb];
    }
  }

  const DepthImage& depth_;
  const Candidate& candidate_;
  uint64_t stream_key_;
  const FilterSettings& s_;
  ThreadPool& pool_;
  std::vector<FilterScratch>& scratch_;
  size_t np_;
  double diameter_;
  const Mesh& fine_mesh_;
  TableSupport table_support_;
  StartSampler start_;
  PoseMoves moves_;
  int n_coarse_;
  size_t np_fine_;
  PoseScorer scorer_;
  ScoringLevel levels_[2];
};

}  // namespace

ObjectEstimate filter_object(const DepthImage& depth, const Camera& camera, const ObjectModel& model,
                             const Candidate& candidate, const std::vector<RenderItem>& fixed,
                             uint64_t stream_key, const FilterSettings& s, ThreadPool& pool,
                             std::vector<FilterScratch>& scratch, const IterationHook& hook) {
  if (s.particles < 1) fail(SRP_E_INVALID_ARG, "particles: must be >= 1");
  if (s.iterations < 1) fail(SRP_E_INVALID_ARG, "iterations: must be >= 1 per object");
  if (scratch.size() < size_t(pool.size())) fail(SRP_E_INTERNAL, "filter_object: scratch smaller than the pool");
  const Box roi = grow_box(candidate.box, s.roi_margin, depth.width, depth.height);
  if (roi.w <= 0 || roi.h <= 0) fail(SRP_E_INVALID_ARG, "detections[" + std::to_string(candidate.detection) + "].bbox: empty inside the image");
  ObjectFilter filter(depth, camera, model, candidate, fixed, stream_key, s, pool, scratch, roi);
  auto [particle, cost] = filter.iterate(hook);
  if (!s.three_dof && s.turn_check && std::isfinite(cost)) std::tie(particle, cost) = filter.turn_check(particle, cost);
  ObjectEstimate best;
  best.camera_from_object = to_pose(particle);
  best.cost = cost;
  return best;
}

}  // namespace srp
