// Label screening (see label_screening.hpp).
#include "perceive/label_screening.hpp"

#include "core/random.hpp"
#include "model/catalog.hpp"

#include <algorithm>
#include <set>
#include <tuple>

namespace srp {

LabelScreeningResult screen_labels(const DepthImage& depth, const Camera& camera, const Catalog& catalog,
                                   const std::vector<Detection>& detections, const std::vector<Candidate>& candidates,
                                   int top_k, const FilterSettings& settings, uint64_t seed, ThreadPool& pool,
                                   std::vector<FilterScratch>& scratch, const IterationHook& hook) {
  LabelScreeningResult res;
  for (const Candidate& c : candidates) res.labels.push_back(c.object_id);
  FilterSettings fs = settings;
  fs.iterations = std::max(4, settings.iterations / std::max(1, top_k));
  fs.turn_check = false;
  std::vector<std::tuple<double, int, int>> pairs;  // (d, candidate, label)
  const std::vector<RenderItem> none;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const Detection& d = detections[size_t(candidates[i].detection)];
    if (top_k < 2 || d.scores.size() < 2) {
      pairs.push_back({-1.0, int(i), candidates[i].object_id});  // nothing to decide: first served
      continue;
    }
    std::vector<std::pair<double, int>> ranked;
    for (const auto& [id, s] : d.scores) ranked.push_back({-s, id});
    std::sort(ranked.begin(), ranked.end());
    for (size_t k = 0; k < ranked.size() && int(k) < top_k; ++k) {
      const int id = ranked[k].second;
      Candidate c = candidates[i];
      c.object_id = id;
      const uint64_t key = mix_seed(mix_seed(seed, 0x5C4EE7ull + i), uint64_t(uint32_t(id)));
      const ObjectEstimate est = filter_object(depth, camera, *catalog.find(id), c, none, key, fs, pool, scratch, hook);
      ++res.filters_run;
      pairs.push_back({est.cost, int(i), id});
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<uint8_t> done(candidates.size(), 0);
  std::set<int> taken;
  for (const auto& [cost, i, id] : pairs)
    if (!done[size_t(i)] && !taken.count(id)) res.labels[size_t(i)] = id, done[size_t(i)] = 1, taken.insert(id);
  for (const auto& [cost, i, id] : pairs)  // all its labels taken: its lowest d
    if (!done[size_t(i)]) res.labels[size_t(i)] = id, done[size_t(i)] = 1;
  return res;
}

}  // namespace srp
