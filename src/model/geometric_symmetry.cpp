// Geometric symmetries of a mesh (see geometric_symmetry.hpp for the search and its criterion).
#include "model/geometric_symmetry.hpp"

#include "core/error.hpp"
#include "model/catalog.hpp"
#include "model/surface_distance.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace srp {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The largest distance from T(p) to the surface over the samples (stops early past `stop`).
double deviation(const SurfaceDistance& surface, const std::vector<Eigen::Vector3d>& samples, const Pose& t,
                 double stop = INFINITY) {
  double worst = 0;
  for (const auto& p : samples) {
    worst = std::max(worst, surface.distance(t * p));
    if (worst > stop) break;
  }
  return worst;
}

// Point-to-point ICP from T(samples) to their nearest surface points: the rigid motion closest to
// T that maps the surface onto itself (a few Kabsch steps). `mean_distance` is the last step's mean
// correspondence distance; the loop stops early once it is past `give_up` after two steps.
Pose refine(const SurfaceDistance& surface, const std::vector<Eigen::Vector3d>& samples, Pose t, int steps, double give_up,
            double& mean_distance) {
  std::vector<Eigen::Vector3d> target(samples.size());
  for (int s = 0; s < steps; ++s) {
    Eigen::Vector3d mp = Eigen::Vector3d::Zero(), mq = Eigen::Vector3d::Zero();
    mean_distance = 0;
    for (size_t i = 0; i < samples.size(); ++i) {
      mean_distance += surface.nearest_sample(t * samples[i], target[i]);
      mp += samples[i];
      mq += target[i];
    }
    mean_distance /= double(samples.size());
    if (s >= 2 && mean_distance > give_up) break;
    mp /= double(samples.size());
    mq /= double(samples.size());
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (size_t i = 0; i < samples.size(); ++i) h += (samples[i] - mp) * (target[i] - mq).transpose();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
    Pose next = Pose::Identity();
    next.linear() = svd.matrixV() * d * svd.matrixU().transpose();
    next.translation() = mq - next.linear() * mp;
    t = next;
  }
  return t;
}

Eigen::Vector3d mesh_bbox_centre(const Mesh& mesh) {
  Eigen::Vector3d lo = mesh.vertices[0].cast<double>(), hi = lo;
  for (const auto& v : mesh.vertices) lo = lo.cwiseMin(v.cast<double>()), hi = hi.cwiseMax(v.cast<double>());
  return (lo + hi) / 2;
}

double rotation_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return std::acos(std::clamp(((a.transpose() * b).trace() - 1) / 2, -1.0, 1.0));
}

Pose turn_about(const Eigen::Vector3d& axis, const Eigen::Vector3d& point, double angle) {
  Pose t = Pose::Identity();
  t.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  t.translation() = point - t.linear() * point;
  return t;
}

// The rotation axis of a proper rotation (unit; any unit vector for the identity).
Eigen::Vector3d rotation_axis(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.axis().normalized();
}

// A candidate symmetry axis through the bounding box's centre.
struct Axis {
  Eigen::Vector3d dir;
  std::string name;
};

// The candidate axes: the model's own x, y, z (exact for models made aligned), then the principal
// axes of the surface samples unless nearly parallel to one of them.
std::vector<Axis> candidate_axes(const std::vector<Eigen::Vector3d>& samples) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : samples) centroid += p;
  centroid /= double(samples.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : samples) cov += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(cov);
  std::vector<Axis> axes;
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) axes.push_back({Eigen::Vector3d::Unit(k), std::string("model ") + names[k]});
  for (int k = 2; k >= 0; --k) {
    const Eigen::Vector3d d = pca.eigenvectors().col(k).normalized();
    bool parallel = false;
    for (const auto& a : axes) parallel = parallel || std::fabs(a.dir.dot(d)) > std::cos(2.0 * kPi / 180);
    if (!parallel) axes.push_back({d, "principal axis " + std::to_string(3 - k)});
  }
  return axes;
}

// The continuous axis from the last accepted turn about candidate direction `dir`: the axis of the
// refined turn (robust to a slightly tilted principal axis), pointing along dir, and a point on
// it: the turn's fixed line, (I - R) p = t off the axis (I - R + a a^T is invertible for a turn
// that is not the identity), moved along it next to the box centre.
void set_continuous_axis(const Pose& last, const Eigen::Vector3d& dir, const Eigen::Vector3d& centre, GeometricSymmetries& out) {
  out.continuous = true;
  out.axis = rotation_axis(last.linear());
  if (out.axis.dot(dir) < 0) out.axis = -out.axis;
  const Eigen::Matrix3d aa = out.axis * out.axis.transpose();
  const Eigen::Vector3d t_off = last.translation() - aa * last.translation();
  const Eigen::Vector3d p = (Eigen::Matrix3d::Identity() - last.linear() + aa).inverse() * t_off;
  out.axis_point = p + out.axis * out.axis.dot(centre - p);
}

}  // namespace

GeometricSymmetries find_geometric_symmetries(const Mesh& mesh, const SymmetrySearchOptions& options) {
  if (mesh.triangles.empty()) fail(SRP_E_INVALID_ARG, "mesh: no triangles");
  if (!(options.tolerance > 0)) fail(SRP_E_INVALID_ARG, "tolerance: must be > 0");
  if (options.samples < 10) fail(SRP_E_INVALID_ARG, "samples: must be >= 10");
  if (options.dense_samples < 100) fail(SRP_E_INVALID_ARG, "dense_samples: must be >= 100");
  const std::vector<Eigen::Vector3d> samples = surface_samples(mesh, options.samples, 0x5E77E7ull);
  // ICP runs on a quarter of the samples; the deviation is measured on all of them.
  std::vector<Eigen::Vector3d> icp_samples;
  for (size_t i = 0; i < samples.size(); i += 4) icp_samples.push_back(samples[i]);
  const SurfaceDistance surface(mesh, options.tolerance, options.dense_samples);
  constexpr int kRefineSteps = 6;

  const Eigen::Vector3d centre = mesh_bbox_centre(mesh);
  const std::vector<Axis> axes = candidate_axes(samples);

  GeometricSymmetries out;
  auto test = [&](const std::string& name, const Pose& candidate) {
    SymmetryTest t;
    t.name = name;
    // The exact turn first (clean numbers for aligned models); refined only when it fails.
    t.transform = candidate;
    t.deviation = deviation(surface, samples, candidate, options.tolerance);
    if (t.deviation <= options.tolerance) {
      t.accepted = true;
      out.tests.push_back(t);
      return t;
    }
    double mean = 0;
    t.transform = refine(surface, icp_samples, candidate, kRefineSteps, options.tolerance, mean);
    const bool stayed = rotation_between(t.transform.linear(), candidate.linear()) <= options.max_refine_angle;
    t.deviation = mean > options.tolerance ? deviation(surface, samples, t.transform, options.tolerance)
                                           : deviation(surface, samples, t.transform);
    t.accepted = stayed && t.deviation <= options.tolerance;
    out.tests.push_back(t);
    return t;
  };

  // Continuous: turns by unrelated angles about the axis must all hold.
  for (const auto& a : axes) {
    bool all = true;
    double worst = 0;
    for (double deg : {23.0, 61.0, 97.0, 149.0}) {
      const SymmetryTest t = test("turn of " + std::to_string(int(deg)) + " deg about the " + a.name, turn_about(a.dir, centre, deg * kPi / 180));
      all = all && t.accepted;
      worst = std::max(worst, t.deviation);
      if (!all) break;
    }
    if (all) {
      const Pose last = out.tests.back().transform;
      set_continuous_axis(last, a.dir, centre, out);
      out.tests.push_back({"continuous about the " + a.name, last, worst, true});
      break;
    }
  }

  // Discrete: n-fold turns about each axis (off the continuous axis), then their compositions.
  std::vector<Pose> found;
  // Known: the identity or a found turn, up to a turn about the continuous axis (f^-1 p about it).
  auto same = [&](const Eigen::Matrix3d& f, const Eigen::Matrix3d& p) {
    const Eigen::Matrix3d rel = f.transpose() * p;
    if (rotation_between(rel, Eigen::Matrix3d::Identity()) < 0.1) return true;
    return out.continuous && std::fabs(rotation_axis(rel).dot(out.axis)) > std::cos(0.1);
  };
  auto known = [&](const Pose& p) {
    if (same(Eigen::Matrix3d::Identity(), p.linear())) return true;
    for (const Pose& f : found)
      if (same(f.linear(), p.linear())) return true;
    return false;
  };
  for (const auto& a : axes) {
    if (out.continuous && std::fabs(a.dir.dot(out.axis)) > std::cos(0.1)) continue;
    for (int n : {2, 4, 3, 6})
      for (int k = 1; k < n; ++k) {
        if (std::gcd(k, n) != 1) continue;  // a turn of a smaller n, tried already
        const Pose cand = turn_about(a.dir, centre, 2 * kPi * k / n);
        if (known(cand)) continue;
        const SymmetryTest t = test(std::to_string(n) + "-fold turn " + std::to_string(k) + " about the " + a.name, cand);
        if (t.accepted && !known(t.transform)) found.push_back(t.transform);
      }
  }
  for (size_t i = 0; i < found.size(); ++i)
    for (size_t j = 0; j < found.size(); ++j) {
      // No finite rotation group with n <= 6 is larger than the icosahedral one (60 with the identity).
      if (found.size() >= 59) break;
      const Pose cand = found[i] * found[j];
      if (known(cand)) continue;
      const SymmetryTest t = test("composition", cand);
      if (t.accepted && !known(t.transform)) found.push_back(t.transform);
    }
  out.discrete = found;
  return out;
}

void apply_symmetries(const GeometricSymmetries& found, ObjectModel& model) {
  model.symmetries = found.discrete;
  model.symmetry = found.continuous ? Symmetry::Continuous : found.discrete.empty() ? Symmetry::None : Symmetry::Discrete;
  model.symmetry_axis = found.continuous ? found.axis : Eigen::Vector3d(0, 0, 1);
  model.symmetry_axis_point = found.continuous ? found.axis_point : Eigen::Vector3d::Zero();
}

}  // namespace srp
