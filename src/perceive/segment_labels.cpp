// Extent labels for proposals (see segment_labels.hpp).
#include "perceive/segment_labels.hpp"

#include "model/catalog.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace srp {
namespace {

double sigma_for(double side) { return 0.005 + 0.1 * side; }

// Cost of a visible length against a model side: the narrow sigma above it, `short_widening`
// times wider below it.
double side_cost(double visible, double side, double short_widening) {
  const double s = sigma_for(side);
  const double e = visible > side ? (visible - side) / s : (side - visible) / (s * short_widening);
  return e * e;
}

}  // namespace

ExtentLabeller::ExtentLabeller(const Catalog& catalog) {
  for (const ObjectModel& m : catalog.objects) {
    ids_.push_back(m.id);
    sizes_.push_back(m.bbox.sizes());
  }
}

double ExtentLabeller::score(const Eigen::Vector3d& model_size, const Eigen::Vector3d& extent) {
  double best = 1e300;
  for (int up = 0; up < 3; ++up) {
    const double a = model_size[(up + 1) % 3], b = model_size[(up + 2) % 3];
    const double length = std::max(a, b), width = std::min(a, b);
    const double cost = side_cost(extent[0], model_size[up], 1.0) + side_cost(extent[1], length, 3.0) +
                        side_cost(extent[2], width, 3.0);
    best = std::min(best, cost);
  }
  return std::exp(-0.5 * best);
}

std::map<int, double> ExtentLabeller::top_labels(const Eigen::Vector3d& extent, int top_k, double min_score) const {
  std::vector<std::pair<double, int>> ranked;
  for (size_t i = 0; i < ids_.size(); ++i) {
    const double s = score(sizes_[i], extent);
    if (s >= min_score) ranked.push_back({s, ids_[i]});
  }
  std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::map<int, double> out;
  for (size_t i = 0; i < ranked.size() && int(i) < top_k; ++i) out[ranked[i].second] = ranked[i].first;
  return out;
}

}  // namespace srp
