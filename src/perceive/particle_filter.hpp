// The per-object particle filter of DIGEST (iterated likelihood weighting, the paper's "Bootstrap
// Filtering for Pose Estimation"): one object of a hypothesis, the objects before it fixed and
// rendered once as a background depth.
//
// Start: positions from the observed points in the box (pushed back along their rays by up to half
// the object's size); 6-DoF orientations from a super-Fibonacci spiral over SO(3) turned by one
// random rotation (even cover, still uniform in distribution), 3-DoF ones upright with a uniform yaw.
// Per iteration: every particle is diffused (annealed zero-mean Gaussian noise: translation per axis,
// rotation as a random axis-angle about the object's box centre; in 3-DoF mode x, y in the table
// plane and yaw about the table normal), rendered in the detection's region of interest over the
// background, and scored by the truncated depth distance d (likelihood.hpp); log-weights
// -lambda_t * d are normalised stably (max subtracted) and systematic resampling picks the parents
// of the next iteration. lambda_t is lambda tempered: the largest value <= lambda keeping the
// effective sample size >= ess_fraction * N (a wide early spread of d would otherwise collapse the
// cloud onto one wrong mode; a converged cloud gets the full lambda). Coarse-to-fine: the first
// `coarse_fraction` of the iterations render coarse_lod into a ROI of at most coarse_roi_side
// pixels, the rest fine_lod at roi_side. 6-DoF flip test: every tenth of the iterations the best
// particle's three half-turns about its box centre (object x, y, z) are scored too, and a better one
// replaces it before resampling (depth from one side leaves an upside-down cup or a back-to-front
// box as a deep local optimum that the diffusion rarely leaves).
// Turn check (6-DoF): at the end, the best particle is turned about the object's x, y and z axes
// through its surface centroid in steps of 30° (33 turns), each turn shifted so that the points it
// shows in the ROI have the centroid the best pose's have, and scored on the fine level; the three
// lowest get a short greedy local search there (rounds of diffused copies, sigmas shrinking), and
// the pose returned is the one of these and the best particle with the lowest d on a wider, finer
// ROI (the box grown by 30 % instead of 10 %, 128 px). The filter's ROI leaves out what the
// detection box does not show, so a pose that swings a part outside it pays nothing there; the
// wider ROI sees that part against the observed table. The same alternatives tried inside the
// filter (quarter-turns in the flip test) cost more than they gain (docs/digest.md, "Turn check").
// Two priors join d wherever it is computed (the filter, the flip test, the turn check), because
// on their own the depth pixels let flat and thin-walled objects hide:
//  - table support (with the table known): a pose sunk into the table by more than a tolerance
//    pays for the excess (an upside-down bowl or tray sunk by its height shows its flat base where
//    the upright one shows its floor, and the table hides the rest);
//  - detection span (optional, off by default): a pose whose silhouette reaches less than
//    min_box_span of the detection box's rows or columns pays up to tau (a pose drawing nothing in
//    the box explains a plate or a tray, 5 mm of floor over the table and thin rims, better than a
//    near miss of its rims).
// The result is the lowest-d particle of the fine stage, or the turn check's choice.
//
// The reference configuration (bench_estimate's "(a)", the paper's way of rendering): with
// full_frame every particle renders the whole frame — the table plane, every fixed object and the
// particle's object, nothing composited in advance — and d is taken over the ROI at the image's own
// resolution (roi_side and coarse_roi_side are then ignored); backend OSMesa draws it with OpenGL
// (llvmpipe) instead of the CPU rasterizer. Both only change how the same d is computed.
//
// Deterministic: every random draw of particle j at iteration t comes from the stream
// (stream_key, t, j), resampling from (stream_key, t) and the turn check's draws from (stream_key,
// turn, round, j), so the result does not depend on the number of threads. Allocation happens once
// per call, never per particle.
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "core/pose.hpp"
#include "perceive/hypotheses.hpp"
#include "perceive/likelihood.hpp"
#include "perceive/pose_scorer.hpp"
#include "render/cpu_rasterizer.hpp"
#include "render/renderer.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace srp {

class ThreadPool;
struct ObjectModel;

struct FilterSettings {
  int particles = 625;
  int fine_particles = 0;          // particles in the fine stage (0 or more than particles = particles)
  int iterations = 100;            // this object's share
  double lambda = 30000;           // per metre of mean pixel distance (the ceiling, see below)
  double ess_fraction = 0.2;       // tempering: keep the effective sample size >= this * N
  LikelihoodParams likelihood;
  bool three_dof = false;          // upright on the table, yaw free (needs camera_from_table)
  bool free_height = false;        // with three_dof: upright but the height above the table free too
                                   // (objects stacked on or standing in others: 4-DoF x, y, z, yaw)
  Pose camera_from_table = Pose::Identity();
  bool table_background = false;   // render the table plane (camera_from_table) as background
  // Diffusion, annealed geometrically from *_start to *_end over the iterations. Translation as a
  // fraction of the object's diameter, rotation in radians.
  double sigma_t_start = 0.08, sigma_t_end = 0.004;
  double sigma_r_start = 0.35, sigma_r_end = 0.015;
  // The turn check at the end of a 6-DoF filter (see the top of this file): its ROI is the box
  // grown by turn_check_margin, sampled at max(turn_check_side, roi_side) pixels on the long side
  // (full_frame: 1:1); each refined turn gets turn_check_rounds rounds of turn_check_draws copies
  // diffused with turn_check_sigma_t (fraction of the diameter) and turn_check_sigma_r (radians),
  // both x0.6 per round.
  bool turn_check = true;
  double turn_check_margin = 0.3;
  int turn_check_side = 128;
  int turn_check_steps = 12;       // turns by 360° / steps about each axis: 3 * (steps - 1) of them
  int turn_check_refined = 3;      // the lowest-d turns that get the local search
  int turn_check_rounds = 6, turn_check_draws = 8;
  double turn_check_sigma_t = 0.05, turn_check_sigma_r = 0.1;
  // Table support: with a table known (table_background), a pose whose lowest vertex (fine_lod
  // mesh) lies more than table_sink_tolerance below the plane pays table_sink_weight per metre of
  // the excess, added to d. Seen from above, a pose sunk into the table hides its lower part behind
  // the table and can show exactly what another pose shows: an upside-down tray sunk by its height
  // shows a flat face where the upright tray shows its floor, an upside-down bowl its base. The
  // tolerance is above the 0-12 mm by which ycbv-dev's GT poses, and DIGEST's own estimates there,
  // lie below the plane fitted to its depth (the table around each object agrees with the plane
  // within 2 mm, so it is the objects' depth that sits about a centimetre deeper). The weight is
  // gentle on purpose: at 1.0 a 400 mm tray tilted by 10° at the start pays more than a pose that
  // draws nothing in the ROI, and the cloud escapes there (docs/digest.md, "Table support": why
  // the prior exists at all).
  bool table_support = true;
  double table_sink_tolerance = 0.015;  // metres
  double table_sink_weight = 0.2;       // added to d (metres) per metre sunk beyond the tolerance
  // Detection span: the detection box is the tight box of what is seen of the object, so the
  // object's drawn silhouette (where it is the nearest surface) reaches every row and column of it.
  // A pose whose silhouette reaches fewer than min_box_span of the box's sample rows or columns
  // pays tau * (1 - span / min_box_span) on top of d. Without it an object the depth barely shows
  // against the table (a plate, a tray whose 5 mm floor lies on it) escapes its box: a pose that
  // draws nothing costs less than a near miss of its rims.
  double min_box_span = 0.0;  // 0 = off (EstimateOptions::min_box_span says why)
  double roi_margin = 0.1;         // the ROI is the box grown by this fraction on each side
  int roi_side = 64, coarse_roi_side = 32;
  double coarse_fraction = 0.5;
  // Meshes (ObjectModel::mesh_at_lod: 0 = full, 1 = the finest simplified, ...). The default
  // catalog LODs are 1000 and 300 triangles; 300 loses thin parts (a mug's handle, and with it the
  // mug's yaw), so both stages default to the 1000-triangle level and coarse means a smaller ROI.
  int fine_lod = 1, coarse_lod = 1;
  // The reference configuration (see the top of this file).
  RenderBackend backend = RenderBackend::Cpu;
  bool full_frame = false;
};

struct ObjectEstimate {
  Pose camera_from_object = Pose::Identity();
  double cost = 0;  // d of the returned particle at the fine level
};

// Called once per iteration on the calling thread; returning false stops the filter, which then
// throws the Error the hook chooses (the hook itself throws: SRP_E_CANCELLED / SRP_E_TIMEOUT).
using IterationHook = std::function<void()>;

// `fixed`: the already-estimated objects (rendered as background). scratch.size() >= pool.size().
ObjectEstimate filter_object(const DepthImage& depth, const Camera& camera, const ObjectModel& model,
                             const Candidate& candidate, const std::vector<RenderItem>& fixed,
                             uint64_t stream_key, const FilterSettings& settings, ThreadPool& pool,
                             std::vector<FilterScratch>& scratch, const IterationHook& hook);

// The ROI the filter uses for a box: grown by `margin` on each side, clipped to the image.
Box grow_box(const Box& box, double margin, int width, int height);

}  // namespace srp
