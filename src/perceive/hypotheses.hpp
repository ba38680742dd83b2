// Candidates and scene hypotheses (the paper's Section "Object Detection and Scene Hypotheses
// Generation"): each detection becomes a candidate C_i = (argmax label, box); with m candidates and
// N_c objects in the scene there are C(m, N_c) hypotheses when N_c <= m (every N_c-subset), else one
// hypothesis holding all m candidates.
#pragma once

#include "perceive/detections.hpp"

#include <cstdint>
#include <vector>

namespace srp {

struct Candidate {
  int detection = 0;    // index into the detections
  int object_id = 0;    // argmax label
  double confidence = 0;
  Box box;
};

// One candidate per detection. `order` of the result: the detections' order.
std::vector<Candidate> make_candidates(const std::vector<Detection>& detections);

// A hypothesis: candidate indices in the order their objects are estimated — by decreasing
// detection confidence, ties by candidate index (the paper estimates the most confident first).
using Hypothesis = std::vector<int>;

// C(m, k), saturating at UINT64_MAX.
uint64_t binomial(int m, int k);

// The hypotheses for these candidates and N_c objects. Throws SRP_E_INVALID_ARG when n_objects < 1
// or when there would be more than max_hypotheses of them (the message gives the count and names
// the option). The list order is lexicographic in candidate index (deterministic).
std::vector<Hypothesis> enumerate_hypotheses(const std::vector<Candidate>& candidates, int n_objects,
                                             uint64_t max_hypotheses);

}  // namespace srp
