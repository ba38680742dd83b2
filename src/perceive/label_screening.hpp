// Labels decided by the likelihood: a detection that carries several catalog labels (the segment
// detector's top-k by extent, or any detector's class scores) gets a short screening filter per
// label (its k best by score), each alone on the detection's box with iterations / k of a full
// object filter and no turn check, so the screening of one detection costs about one full filter.
// Each screening ends with the cost d of its best pose on the box's pixels (the same pixels for
// every label, so the costs compare). The assignment: (detection, label) pairs by increasing d,
// each detection takes the first pair whose label no other detection holds yet (each catalog
// object at most once per scene); a detection whose labels are all taken keeps its lowest-d one.
// Deterministic: each screening's random stream is derived from the seed, the detection and the
// label.
#pragma once

#include "perceive/hypotheses.hpp"
#include "perceive/particle_filter.hpp"

#include <cstdint>
#include <vector>

namespace srp {

class Catalog;

struct LabelScreeningResult {
  std::vector<int> labels;   // per candidate: the catalog id chosen
  int filters_run = 0;       // screening filters computed
};

// candidates[i] belongs to detections[candidates[i].detection]; top_k >= 2 screens that many
// labels of each detection with more than one (the others keep theirs).
LabelScreeningResult screen_labels(const DepthImage& depth, const Camera& camera, const Catalog& catalog,
                                   const std::vector<Detection>& detections, const std::vector<Candidate>& candidates,
                                   int top_k, const FilterSettings& settings, uint64_t seed, ThreadPool& pool,
                                   std::vector<FilterScratch>& scratch, const IterationHook& hook);

}  // namespace srp
