// Geometric symmetries of a mesh, found from its shape alone: the rotations about axes through the
// centre of its bounding box that map the surface onto itself within a tolerance. For a depth-only
// estimator they are exactly the poses it cannot tell apart (a box turned end over end, a can
// turned about its axis), so evaluation should count them as equal (BOP's symmetry-aware errors);
// BOP datasets annotate them in models_info.json, but not every dataset does (the YCB-V dev
// frames' models_info has none), and an annotation made with the texture in mind (BOP's YCB-V)
// lists fewer than the geometry has.
//
// Search: the candidate axes are the model's own x, y, z axes and the surface's principal axes;
// about each, the n-fold turns (n = 2, 3, 4, 6) and a continuous-symmetry test (turns by four
// unrelated angles must all hold). A candidate that fails exactly is refined by a few
// point-to-point ICP steps (scan meshes are never aligned exactly with their axes) and kept only
// when it stays within `max_refine_angle` of the candidate turn. The deviation of a motion T
// is the largest distance from T(p) to the surface over area-uniform surface samples p (BOP's
// MSSD of T against the identity; the surface stood in for by a dense sample of it, so the
// deviation reads about its spacing high): a symmetry when it is at most `tolerance`. Compositions of the
// accepted turns are tested too, so the result is the whole group (a square bar: 7 turns).
// Deterministic: the samples come from a fixed seed.
#pragma once

#include "core/pose.hpp"
#include "model/mesh.hpp"

#include <string>
#include <vector>

namespace srp {

struct ObjectModel;

struct SymmetrySearchOptions {
  double tolerance = 0.005;            // metres: the largest surface deviation of a symmetry
  int samples = 1000;                  // surface samples for the deviation
  int dense_samples = 200000;          // the surface's stand-in for nearest points (spacing ~1 mm
                                       // on a 20 cm box: the deviation reads up to that much high)
  double max_refine_angle = 0.2;       // radians the ICP refinement may move a candidate turn
};

struct SymmetryTest {
  std::string name;     // e.g. "2-fold about the principal axis 1", "continuous about z"
  Pose transform;       // object_from_object, refined
  double deviation = 0; // metres (max over the samples)
  bool accepted = false;
};

struct GeometricSymmetries {
  bool continuous = false;             // a continuous axis (its turns subsume the discrete ones about it)
  Eigen::Vector3d axis{0, 0, 1};       // unit, object frame
  Eigen::Vector3d axis_point{0, 0, 0}; // a point on the axis (object frame, metres)
  std::vector<Pose> discrete;          // identity excluded; with `continuous`: the turns off its axis
  std::vector<SymmetryTest> tests;     // every candidate tried, for reports
};

// Throws SRP_E_INVALID_ARG for a mesh without triangles or a non-positive tolerance.
GeometricSymmetries find_geometric_symmetries(const Mesh& mesh, const SymmetrySearchOptions& options = {});

// Replaces the model's symmetry annotation (symmetry, symmetry_axis, symmetry_axis_point,
// symmetries) by the found one.
void apply_symmetries(const GeometricSymmetries& found, ObjectModel& model);

}  // namespace srp
