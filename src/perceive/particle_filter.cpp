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

namespace srp {

Box grow_box(const Box& box, double margin, int width, int height) {
  const int gx = int(std::ceil(box.w * margin)), gy = int(std::ceil(box.h * margin));
  const int x0 = std::max(0, box.x - gx), y0 = std::max(0, box.y - gy);
  const int x1 = std::min(width, box.x + box.w + gx), y1 = std::min(height, box.y + box.h + gy);
  return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

namespace {

constexpr double kPi = 3.14159265358979323846;


}  // namespace

ObjectEstimate filter_object(const DepthImage& depth, const Camera& camera, const ObjectModel& model,
                             const Candidate& candidate, const std::vector<RenderItem>& fixed,
                             uint64_t stream_key, const FilterSettings& s, ThreadPool& pool,
                             std::vector<FilterScratch>& scratch, const IterationHook& hook) {
  if (s.particles < 1) fail(SRP_E_INVALID_ARG, "particles: must be >= 1");
  if (s.iterations < 1) fail(SRP_E_INVALID_ARG, "iterations: must be >= 1 per object");
  if (scratch.size() < size_t(pool.size())) fail(SRP_E_INTERNAL, "filter_object: scratch smaller than the pool");
  const size_t np = size_t(s.particles);
  const Box roi = grow_box(candidate.box, s.roi_margin, depth.width, depth.height);
  if (roi.w <= 0 || roi.h <= 0) fail(SRP_E_INVALID_ARG, "detections[" + std::to_string(candidate.detection) + "].bbox: empty inside the image");

  // ---- Initialisation support: the valid observed points inside the box. ----------------------
  std::vector<Eigen::Vector3d> seeds;
  {
    const Box& b = candidate.box;
    const int step = std::max(1, int(std::sqrt(double(b.w) * b.h / 4096.0)));  // at most ~4k points
    for (int y = b.y; y < b.y + b.h; y += step)
      for (int x = b.x; x < b.x + b.w; x += step) {
        const float z = depth.at(x, y);
        if (z > 0 && std::isfinite(z)) seeds.push_back(camera.unproject(x, y, z));
      }
    if (seeds.empty()) {
      // No depth in the box: place the object at the median depth of the frame along the box's rays.
      std::vector<float> zs;
      for (float z : depth.pixels)
        if (z > 0 && std::isfinite(z)) zs.push_back(z);
      if (zs.empty()) fail(SRP_E_INVALID_ARG, "depth: the image has no valid depth pixel");
      std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
      const double zm = zs[zs.size() / 2];
      for (int y = b.y; y < b.y + b.h; y += step)
        for (int x = b.x; x < b.x + b.w; x += step) seeds.push_back(camera.unproject(x, y, zm));
    }
  }
  const Eigen::Vector3d centre = model.bbox.center();  // object frame
  const Eigen::Vector3d half = model.bbox.sizes() / 2;
  const double push_max = half.mean();
  const double diameter = model.diameter > 0 ? model.diameter : 2 * half.norm();
  const Pose table_from_camera = s.camera_from_table.inverse();
  const Mesh& fine_mesh = model.mesh_at_lod(s.fine_lod);
  const TableSupport table_support = table_support_for(s, fine_mesh);

  // 6-DoF start orientations: a super-Fibonacci spiral over SO(3) (Alexa, CVPR 2022) turned by one
  // random rotation per filter, so that the first iteration's particles cover the orientations
  // evenly (independent uniform draws leave gaps and clumps of about their own spacing).
  const Eigen::Quaterniond spiral_turn = Rng(mix_seed(stream_key, 0x50F1B0ull)).rotation();
  auto spiral_rotation = [&](size_t j) {
    constexpr double kPhi = 1.4142135623730951, kPsi = 1.533751168755204288118041;  // sqrt(2); x^4 = x + 4
    const double t = (double(j) + 0.5) / double(np);
    const double r = std::sqrt(t), rr = std::sqrt(1.0 - t);
    const double a = 2 * kPi * (double(j) + 0.5) / kPhi, b = 2 * kPi * (double(j) + 0.5) / kPsi;
    const Eigen::Quaterniond q(rr * std::cos(b), r * std::sin(a), r * std::cos(a), rr * std::sin(b));  // w, x, y, z
    return (spiral_turn * q).normalized();
  };
  auto init_particle = [&](Rng& rng, size_t j) {
    PoseParticle p;
    const Eigen::Vector3d& seed = seeds[rng.below(seeds.size())];
    const double push = rng.uniform(0.0, push_max);
    if (!s.three_dof) {
      p.q = spiral_rotation(j);
      const Eigen::Vector3d c = seed + seed.normalized() * push;  // box centre, pushed along the ray
      p.t = c - p.q * centre;
    } else {
      // Upright on the table: object z = table normal, yaw uniform, resting on the plane.
      const Eigen::Vector3d st = table_from_camera * seed, cam = table_from_camera.translation();
      Eigen::Vector2d dir(st.x() - cam.x(), st.y() - cam.y());
      dir = dir.norm() > 1e-9 ? Eigen::Vector2d(dir.normalized()) : Eigen::Vector2d(1, 0);
      const double yaw = rng.uniform(0.0, 6.283185307179586);
      const Eigen::Matrix3d rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Vector3d rc = rz * centre;
      Eigen::Vector3d tt(st.x() + dir.x() * push - rc.x(), st.y() + dir.y() * push - rc.y(), -model.bbox.min().z());
      // Free height: the bottom anywhere between the table and the seen point.
      if (s.free_height) tt.z() += rng.uniform(0.0, std::max(0.0, st.z()));
      Pose table_from_object = Pose::Identity();
      table_from_object.linear() = rz;
      table_from_object.translation() = tt;
      const Pose cfo = s.camera_from_table * table_from_object;
      p.q = Eigen::Quaterniond(cfo.linear());
      p.t = cfo.translation();
    }
    return p;
  };
  const PoseMoves moves = pose_moves_for(s, centre);

  // ---- Levels: coarse (small ROI) then fine (full ROI). -------------------------------------------
  const int n_iter = s.iterations;
  const int n_coarse = std::clamp(int(std::floor(n_iter * s.coarse_fraction)), 0, n_iter - 1);
  const Mesh& coarse_mesh = model.mesh_at_lod(s.coarse_lod);
  PoseScorer scorer(depth, camera, fixed, s, table_support, scratch);
  ScoringLevel levels[2];
  levels[1] = scorer.make_level(roi, candidate.box, s.roi_side, fine_mesh);
  if (n_coarse > 0) levels[0] = scorer.make_level(roi, candidate.box, s.coarse_roi_side, coarse_mesh);

  // Coarse-to-fine in the particle count too: the fine stage refines a cloud that the coarse stage
  // has already concentrated, so it may run fewer particles (resampled down at the switch).
  const size_t np_fine = s.fine_particles > 0 ? std::min(np, size_t(s.fine_particles)) : np;
  auto particles_at = [&](int it) { return it < n_coarse ? np : np_fine; };
  std::vector<PoseParticle> cur(np), parents(np);
  std::vector<double> cost(np), logw(np);
  std::vector<uint32_t> pick(np);
  ObjectEstimate best;
  best.cost = INFINITY;
  PoseParticle best_particle;

  auto particle_cost = [&](const ScoringLevel& lv, const PoseParticle& p, FilterScratch& sc) { return scorer.cost(lv, p, sc); };
  const int flip_every = std::max(1, s.iterations / 10);
  for (int it = 0; it < n_iter; ++it) {
    if (hook) hook();
    const ScoringLevel& lv = levels[it < n_coarse ? 0 : 1];
    const size_t n = particles_at(it), n_next = particles_at(it + 1);
    const size_t grain = std::max<size_t>(8, n / size_t(4 * pool.size()) + 1);
    const double a = n_iter > 1 ? double(it) / double(n_iter - 1) : 1.0;
    const double sig_t = diameter * s.sigma_t_start * std::pow(s.sigma_t_end / s.sigma_t_start, a);
    const double sig_r = s.sigma_r_start * std::pow(s.sigma_r_end / s.sigma_r_start, a);
    const uint64_t it_key = mix_seed(stream_key, uint64_t(it));
    pool.parallel_for(n, grain, [&](size_t b, size_t e, int slot) {
      FilterScratch& sc = scratch[size_t(slot)];
      for (size_t j = b; j < e; ++j) {
        Rng rng(mix_seed(it_key, j));
        cur[j] = it == 0 ? init_particle(rng, j) : moves.diffuse(parents[j], rng, sig_t, sig_r);
        cost[j] = particle_cost(lv, cur[j], sc);
      }
    });
    // Serial part: best so far, normalised weights, systematic resampling.
    size_t jbest = 0;
    for (size_t j = 1; j < n; ++j)
      if (cost[j] < cost[jbest]) jbest = j;
    // 6-DoF flip test: depth seen from one side leaves the half-turns about the object's axes (a cup
    // upside down, a box back to front) as deep local optima that diffusion rarely crosses. Every
    // tenth of the run the best particle's three half-turns about its box centre are scored, and
    // a better one takes its place (and so the resampling).
    if (!s.three_dof && it > 0 && it % flip_every == 0) {
      for (int axis = 0; axis < 3; ++axis) {
        const PoseParticle f = moves.half_turn(cur[jbest], axis);
        const double fc = particle_cost(lv, f, scratch[0]);
        if (fc < cost[jbest]) cur[jbest] = f, cost[jbest] = fc;
      }
    }
    if (it >= n_coarse && cost[jbest] < best.cost) {
      best.cost = cost[jbest];
      best_particle = cur[jbest];
    }
    if (it + 1 == n_iter) break;
    // Tempered weights: the largest lambda_t <= lambda whose effective sample size stays above
    // ess_fraction * N (bisection), so that an early, wide spread of d cannot collapse the cloud
    // onto a few particles while a converged cloud still gets the full selection pressure.
    auto weights = [&](double lam) {
      double sum = 0, sum2 = 0;
      for (size_t j = 0; j < n; ++j) {
        const double w = std::exp(-lam * (cost[j] - cost[jbest]));  // max log-weight subtracted: (0, 1]
        logw[j] = w;
        sum += w;
        sum2 += w * w;
      }
      return sum * sum / sum2;
    };
    double lam = s.lambda;
    const double ess_min = s.ess_fraction * double(n);
    if (weights(lam) < ess_min) {
      double lo = 0, hi = lam;
      for (int b = 0; b < 24; ++b) {
        const double mid = 0.5 * (lo + hi);
        (weights(mid) < ess_min ? hi : lo) = mid;
      }
      lam = lo;
      weights(lam);
    }
    double wsum = 0;
    for (size_t j = 0; j < n; ++j) wsum += logw[j];
    Rng rr(mix_seed(it_key, 0xFFFFFFFFull + np));
    const double stepw = wsum / double(n_next);
    double u = rr.uniform() * stepw, acc = logw[0];
    size_t k = 0;
    for (size_t j = 0; j < n_next; ++j) {
      while (u > acc && k + 1 < n) acc += logw[++k];
      pick[j] = uint32_t(k);
      u += stepw;
    }
    for (size_t j = 0; j < n_next; ++j) parents[j] = cur[pick[j]];
  }
  best.camera_from_object = to_pose(best_particle);
  // ---- Turn check (6-DoF): the best pose against its turned alternatives on a wider ROI. -----------
  if (!s.three_dof && s.turn_check && std::isfinite(best.cost)) {
    const Box wide_roi = grow_box(candidate.box, s.turn_check_margin, depth.width, depth.height);
    const ScoringLevel wide = scorer.make_level(wide_roi, candidate.box, std::max(s.turn_check_side, s.roi_side), fine_mesh);
    // The centroid of the points a pose shows in the fine ROI (its object drawn alone).
    auto shown_centroid = [&](const PoseParticle& p, FilterScratch& sc) -> std::optional<Eigen::Vector3d> {
      const RoiView& v = levels[1].view;
      std::fill(sc.depth.begin(), sc.depth.begin() + long(v.size()), 0.f);
      RenderItem item;
      item.mesh = &fine_mesh;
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
    };
    // Each turn is about the surface's centroid (on a curved object, a banana, the box centre lies
    // off the body), then shifted so that it shows its surface where the best pose shows its own.
    const Eigen::Vector3d pivot = fine_mesh.surface_centroid();
    const Eigen::Vector3d c = best_particle.t + best_particle.q * pivot;
    const std::optional<Eigen::Vector3d> best_shown = shown_centroid(best_particle, scratch[0]);
    const int steps = std::max(2, s.turn_check_steps);
    const size_t n_turns = 3 * size_t(steps - 1);
    std::vector<PoseParticle> turned(n_turns);
    std::vector<double> turned_cost(n_turns);
    pool.parallel_for(n_turns, 1, [&](size_t b, size_t e, int slot) {
      FilterScratch& sc = scratch[size_t(slot)];
      for (size_t k = b; k < e; ++k) {
        const int axis = int(k) / (steps - 1), step = int(k) % (steps - 1) + 1;
        PoseParticle& f = turned[k];
        f.q = (best_particle.q * Eigen::Quaterniond(Eigen::AngleAxisd(2 * kPi * step / steps, Eigen::Vector3d::Unit(axis))))
                  .normalized();
        f.t = c - f.q * pivot;
        for (int pass = 0; pass < 2 && best_shown; ++pass)
          if (const auto shown = shown_centroid(f, sc)) f.t += *best_shown - *shown;
        turned_cost[k] = particle_cost(levels[1], f, sc);
      }
    });
    // The most promising turns (lowest d on the fine level) get a greedy local search there: rounds
    // of diffused copies, sigmas shrinking; then each is judged with the best pose on the wide ROI.
    std::vector<size_t> order(n_turns);
    std::iota(order.begin(), order.end(), size_t(0));
    const size_t keep = std::min(n_turns, size_t(std::max(0, s.turn_check_refined)));
    std::partial_sort(order.begin(), order.begin() + long(keep), order.end(),
                      [&](size_t a, size_t b) { return turned_cost[a] < turned_cost[b] || (turned_cost[a] == turned_cost[b] && a < b); });
    std::vector<PoseParticle> draws(size_t(std::max(1, s.turn_check_draws)));
    std::vector<double> draw_costs(draws.size());
    const uint64_t check_key = mix_seed(stream_key, 0x7C4Eull);
    PoseParticle chosen = best_particle;
    double chosen_wide = particle_cost(wide, best_particle, scratch[0]), chosen_fine = best.cost;
    for (size_t r = 0; r < keep; ++r) {
      PoseParticle f = turned[order[r]];
      double fc = turned_cost[order[r]];
      for (int round = 0; round < s.turn_check_rounds; ++round) {
        const double shrink = std::pow(0.6, round);
        const uint64_t round_key = mix_seed(check_key, uint64_t(order[r]) * 64 + uint64_t(round));
        pool.parallel_for(draws.size(), 1, [&](size_t b, size_t e, int slot) {
          for (size_t j = b; j < e; ++j) {
            Rng rng(mix_seed(round_key, j));
            draws[j] = moves.diffuse(f, rng, diameter * s.turn_check_sigma_t * shrink, s.turn_check_sigma_r * shrink);
            draw_costs[j] = particle_cost(levels[1], draws[j], scratch[size_t(slot)]);
          }
        });
        const size_t jb = size_t(std::min_element(draw_costs.begin(), draw_costs.end()) - draw_costs.begin());
        if (draw_costs[jb] < fc) f = draws[jb], fc = draw_costs[jb];
      }
      const double wc = particle_cost(wide, f, scratch[0]);
      if (wc < chosen_wide) chosen = f, chosen_wide = wc, chosen_fine = fc;
    }
    best.camera_from_object = to_pose(chosen);
    best.cost = chosen_fine;
  }
  return best;
}

}  // namespace srp
