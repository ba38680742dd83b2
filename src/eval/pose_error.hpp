// Pose errors of one estimate against one ground-truth pose, symmetry-aware:
//  - the paper's criterion: translation error and rotation error, where rotation about a continuous
//    symmetry axis is ignored (the angle between the estimated and true axis directions; the
//    translation error is then that of the axis point, model.symmetry_axis_point) and a
//    discrete symmetry set is minimised over;
//  - BOP's MSSD (max symmetry-aware surface distance, metres) and MSPD (max symmetry-aware
//    projection distance, pixels), minimised over the symmetry set with continuous symmetries
//    discretised as the BOP toolkit does (steps of at most 1 % of the diameter along the rim).
#pragma once

#include "core/camera.hpp"
#include "core/pose.hpp"
#include "model/catalog.hpp"

#include <vector>

namespace srp::eval {

// The symmetry transforms (object_from_object) of a model, identity first: the discrete set, and
// for a continuous axis `continuous_steps` rotations about it combined with each discrete one.
std::vector<Pose> symmetry_transforms(const ObjectModel& model, int continuous_steps = 315);

struct RotationTranslationError {
  double translation = 0;  // metres
  double rotation = 0;     // radians, symmetry-aware (see above)
};

// Paper's criterion; the discrete symmetry that minimises the rotation error also gives the
// translation error (its offset applied).
RotationTranslationError rt_error(const ObjectModel& model, const Pose& estimate, const Pose& truth);

// Geodesic angle of a rotation (radians, [0, pi]).
double rotation_angle(const Eigen::Matrix3d& r);

// The sample points of a model used by MSSD/MSPD: at most `max_points` vertices, a fixed stride
// through the vertex list (deterministic).
std::vector<Eigen::Vector3d> model_points(const ObjectModel& model, size_t max_points = 1000);

double mssd(const std::vector<Eigen::Vector3d>& points, const std::vector<Pose>& symmetries, const Pose& estimate,
            const Pose& truth);
double mspd(const std::vector<Eigen::Vector3d>& points, const std::vector<Pose>& symmetries, const Pose& estimate,
            const Pose& truth, const Camera& camera);

}  // namespace srp::eval
