// DIGEST scene estimation: detections -> candidates -> hypotheses -> per-hypothesis sequential
// particle filtering on rendered depth -> scene refinement (each object re-fitted with all the
// others known, scene_refinement.hpp) -> ranking. The internal C++ entry point behind srp_estimate.
//
// Work shared between hypotheses: a hypothesis estimates its candidates in a fixed order (by
// decreasing confidence), and the filter for its k-th candidate depends only on the ordered prefix
// of candidates before it (their estimates are fixed as background) and on the candidate itself.
// Results are cached by that ordered prefix, and the filter's random stream is derived from it
// (not from the hypothesis index), so a cached result is bit-identical to a recomputed one: with m
// candidates and N_c = 2, the C(m, 2) hypotheses need at most m - 1 first-object filters instead of
// C(m, 2). The scene refinement needs a hypothesis's whole scene, so it runs once per hypothesis.
//
// Ranking: every hypothesis's final scene is rendered (finest LOD) over the union of ALL candidates'
// boxes — the same pixels for every hypothesis, so the costs are comparable — sampled at most
// rank_side pixels on the long side; its log-likelihood is -lambda * d there. The best is returned.
//
// Time budget / cancellation (checked once per filter iteration on the calling thread):
//   - progress(fraction) returning false throws srp::Error(SRP_E_CANCELLED) within one iteration;
//   - when time_budget_s > 0 runs out: with timeout_returns_best and at least one hypothesis
//     complete, the best complete hypothesis is returned (timed_out = true in the result); otherwise
//     srp::Error(SRP_E_TIMEOUT) is thrown.
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "core/scene.hpp"
#include "perceive/detections.hpp"
#include "perceive/hypotheses.hpp"
#include "render/renderer.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace srp {

class Catalog;

enum class PoseMode { SixDof, ThreeDof };

struct EstimateOptions {
  PoseMode mode = PoseMode::SixDof;
  int particles = 625;             // per object filter (the paper's)
  int iterations = 400;            // per hypothesis, split evenly over its objects (the paper's)
  double lambda = 30000;           // w = exp(-lambda * d), d the mean truncated distance in metres
  double ess_fraction = 0.2;       // tempering of lambda (particle_filter.hpp); 0 = plain lambda
  double truncation = 0.02;        // tau, metres (likelihood.hpp)
  uint64_t seed = 1;
  int threads = 0;                 // 0 = all cores
  double time_budget_s = 0;        // <= 0: none
  bool timeout_returns_best = false;
  uint64_t max_hypotheses = 1000;
  int roi_side = 64;               // fine ROI sampling (pixels on the long side)
  int coarse_roi_side = 32;        // coarse ROI sampling
  double coarse_fraction = 0.5;    // of each object's iterations at the coarse level
  int coarse_lod = 1;              // mesh level of the coarse stage (ObjectModel::mesh_at_lod)
  // Particles of the fine stage: the coarse stage's cloud is resampled down to this many at the
  // switch (0 = particles; more than particles means particles). The fine stage refines a cloud
  // the coarse stage has already concentrated, so it needs fewer particles for the same accuracy
  // (docs/digest.md, "The fast default").
  int fine_particles = 250;
  int fine_lod = 1;                // mesh level of the fine stage and of the fixed objects
  // 6-DoF: at the end of each object's filter, its pose turned about its axes in 30° steps is
  // judged on a wider ROI (particle_filter.hpp): the filter's own ROI cannot see a part that a
  // turned pose swings outside the detection box, so there a wrong turn can cost less than the
  // right pose (docs/digest.md, "Turn check").
  bool turn_check = true;
  // Priors of the filter's cost (particle_filter.hpp, FilterSettings). table_support: with the
  // table known, a pose sunk into it by more than 1.5 cm pays for the excess: seen from above, an
  // upside-down bowl, tray or mug sunk into the table by its height shows its flat base where the
  // upright one shows its floor, and the table hides the rest, so depth alone cannot tell them
  // apart (docs/digest.md, "Table support").
  // min_box_span (0 = off, the default): a pose whose silhouette reaches less than this fraction of
  // its detection box's rows or columns pays up to tau. It helps flat objects that escape their
  // box (plates, trays) but costs objects whose silhouette truly leaves part of the box empty
  // (mugs, bananas), and the scene refinement's resting starts find the flat objects without it,
  // so it is off (docs/digest.md, "Box span").
  bool table_support = true;
  double min_box_span = 0.0;
  // Scene refinement (scene_refinement.hpp): after each hypothesis's sequence, every object
  // re-fitted by a local search on d with all the others in the background; this many sweeps over
  // the objects (0 = off).
  int refine_sweeps = 1;
  // How d is computed (particle_filter.hpp): the CPU rasterizer or OSMesa, into the ROI over a
  // background composited once (fast) or the whole frame with every fixed object per particle.
  RenderBackend render_backend = RenderBackend::Cpu;
  bool full_frame = false;
  int rank_side = 160;             // ranking render resolution (long side of the union of boxes)
  std::optional<Pose> camera_from_table;  // fitted with fit_table_plane when absent (3-DoF: required
                                          // to succeed; 6-DoF: used when a plane is found)
  bool table_background = true;    // render the table plane behind the objects in the likelihood
  bool free_height = false;        // ThreeDof only: upright with a free height (stacks, containers)
  std::function<bool(double)> progress;   // fraction done in [0, 1]; false = cancel
  // Labels (label_screening.hpp): 1 = each candidate takes its detection's argmax label; k >= 2 =
  // the k best labels of each detection that carries several are screened by short filters and
  // the assignment with the lowest costs (each catalog object at most once) is estimated.
  int label_top_k = 1;
};

struct HypothesisResult {
  Hypothesis candidates;           // indices into EstimateResult::candidates, estimation order
  std::vector<SceneObject> objects;  // one per candidate, same order; score = inlier fraction
  double cost = 0;                 // d over the union of boxes
  double log_likelihood = 0;       // -lambda * cost
  bool complete = false;           // false when the time budget stopped it
};

struct EstimateResult {
  Scene scene;                     // the best hypothesis's objects (sorted as estimated)
  int best_hypothesis = -1;
  std::vector<Candidate> candidates;
  std::vector<HypothesisResult> hypotheses;
  int filters_run = 0;             // object filters computed (after sharing)
  int filters_needed_unshared = 0; // sum of hypothesis sizes
  int screening_filters = 0;       // label screening filters (label_top_k >= 2)
  bool timed_out = false;
};

// The reference configuration of bench_estimate, the paper's way: its budget (625 particles x 400
// iterations), one full-resolution stage (no coarse level), every particle rendering the whole
// frame with OSMesa. The same meshes (fine_lod) as the default, so that only the search budget and
// the rendering differ.
EstimateOptions reference_estimate_options();

// Validates the inputs (depth size = camera size, detections as in validate_detections, n_objects
// in [1, 64], options in range: each SRP_E_INVALID_ARG naming the field) and estimates the scene.
EstimateResult estimate_scene(const DepthImage& depth, const Camera& camera, const Catalog& catalog,
                              std::vector<Detection> detections, int n_objects, const EstimateOptions& options);

}  // namespace srp
