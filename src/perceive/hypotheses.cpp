// Candidates and hypothesis enumeration (see hypotheses.hpp).
#include "perceive/hypotheses.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <string>

namespace srp {

std::vector<Candidate> make_candidates(const std::vector<Detection>& detections) {
  std::vector<Candidate> out;
  out.reserve(detections.size());
  for (size_t i = 0; i < detections.size(); ++i)
    out.push_back({int(i), detections[i].best_label(), detections[i].best_score(), detections[i].box});
  return out;
}

uint64_t binomial(int m, int k) {
  if (k < 0 || m < 0 || k > m) return 0;
  k = std::min(k, m - k);
  uint64_t r = 1;
  for (int i = 1; i <= k; ++i) {
    // r * (m - k + i) / i is exact at every step (it is C(m - k + i, i)); guard the product.
    const uint64_t f = uint64_t(m - k + i);
    if (r > UINT64_MAX / f) return UINT64_MAX;
    r = r * f / uint64_t(i);
  }
  return r;
}

std::vector<Hypothesis> enumerate_hypotheses(const std::vector<Candidate>& candidates, int n_objects,
                                             uint64_t max_hypotheses) {
  const int m = int(candidates.size());
  if (n_objects < 1) fail(SRP_E_INVALID_ARG, "n_objects: must be >= 1 (got " + std::to_string(n_objects) + ")");
  if (m == 0) fail(SRP_E_INVALID_ARG, "detections: no candidates to build hypotheses from");
  const int k = std::min(n_objects, m);
  const uint64_t count = binomial(m, k);
  if (count > max_hypotheses)
    fail(SRP_E_INVALID_ARG, "n_objects: " + std::to_string(m) + " candidates choose " + std::to_string(k) +
                                " gives " + (count == UINT64_MAX ? std::string("more than 2^64") : std::to_string(count)) +
                                " hypotheses, above max_hypotheses = " + std::to_string(max_hypotheses) +
                                " (drop low-confidence detections or raise the cap)");
  auto by_confidence = [&](int a, int b) {
    if (candidates[size_t(a)].confidence != candidates[size_t(b)].confidence)
      return candidates[size_t(a)].confidence > candidates[size_t(b)].confidence;
    return a < b;
  };
  std::vector<Hypothesis> out;
  out.reserve(size_t(count));
  std::vector<int> pick(static_cast<size_t>(k), 0);
  for (int i = 0; i < k; ++i) pick[size_t(i)] = i;
  while (true) {
    Hypothesis h = pick;
    std::sort(h.begin(), h.end(), by_confidence);
    out.push_back(std::move(h));
    // Next k-combination in lexicographic order.
    int i = k - 1;
    while (i >= 0 && pick[size_t(i)] == m - k + i) --i;
    if (i < 0) break;
    ++pick[size_t(i)];
    for (int j = i + 1; j < k; ++j) pick[size_t(j)] = pick[size_t(j - 1)] + 1;
  }
  return out;
}

}  // namespace srp
