// Labels for an object proposal without training: each catalog object scored by how well its
// dimensions explain the proposal's visible 3-D extent (segment_detector.hpp measures it in the
// table frame: height, footprint length and width).
//
// For each way the model can stand (each of its three bounding-box sides vertical) the height must
// match that side and the footprint the other two. A view shows only part of an object, so the
// visible extent bounds the model's from below: exceeding a model side costs
// ((excess) / sigma)^2 with sigma = 5 mm + 10 % of the side, falling short costs the same with
// sigma three times wider (the footprint's far half is often hidden), and the height, which the
// top face shows whole, is held to the narrow sigma both ways. The score is exp(-cost / 2) of the
// best way to stand, in (0, 1].
#pragma once

#include <Eigen/Core>

#include <map>
#include <vector>

namespace srp {

class Catalog;

class ExtentLabeller {
 public:
  explicit ExtentLabeller(const Catalog& catalog);

  // extent: metres (height, footprint length >= width). The top_k best catalog ids with scores
  // >= min_score (fewer when fewer pass; ties: the smaller id).
  std::map<int, double> top_labels(const Eigen::Vector3d& extent, int top_k, double min_score) const;
  // One model's score for the extent, in (0, 1].
  static double score(const Eigen::Vector3d& model_size, const Eigen::Vector3d& extent);

  size_t size() const { return sizes_.size(); }

 private:
  std::vector<int> ids_;
  std::vector<Eigen::Vector3d> sizes_;  // bounding-box side lengths, metres
};

}  // namespace srp
