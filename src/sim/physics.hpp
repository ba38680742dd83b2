// Rigid-body settling with Bullet: drop objects onto a static table (and onto / into objects that
// are already settled) and run the simulation until everything is at rest.
//
// Shapes: a moving object is the convex hull of its mesh (btConvexHullShape, exact hull from
// btConvexHullComputer) placed around its centre of mass (volume centroid of the closed mesh), so
// that a mug lies down like a mug rather than rolling back up like a weeble. A frozen (static)
// object that holds things (catalog support "in" or "on": tray, bowl, plate, box) is its exact
// triangle mesh (btBvhTriangleMeshShape) so that its cavity or well holds what is dropped onto it
// (a plate's hull would fill its well); other frozen objects keep their hull. The real mesh lies inside its hull, so hull contacts at rest mean no
// interpenetration of the real meshes (checked separately with FCL, sim/contact_check.hpp).
//
// Deterministic: single-threaded Bullet with a fixed time step and a fixed rest criterion gives
// the same result for the same input.
#pragma once

#include "core/pose.hpp"
#include "model/catalog.hpp"

#include <memory>
#include <vector>

namespace srp::sim {

struct PhysicsOptions {
  double time_step = 1.0 / 240.0;  // seconds per step (no sub-stepping)
  int max_steps = 1440;            // 6 s of simulated time at most
  int rest_steps = 48;             // consecutive quiet steps that count as "at rest"
  double rest_linear = 0.002;      // m/s
  double rest_angular = 0.02;      // rad/s
  double margin = 0.0005;          // collision margin of hulls and meshes, metres
  double friction = 0.7;
  double density = 400.0;          // kg/m^3
  Eigen::Vector2d table_half_extents{0.6, 0.4};  // table top, metres; its top is z = 0
  // Convex hulls with polyhedral features (separating axes and face clipping, Bullet's
  // initializePolyhedralFeatures): a flat face resting on a flat face gets a stable contact patch,
  // so a can released 2 mm above a plate or a box stands on it instead of rocking off. The
  // manipulation simulator (execute/sim_robot.hpp), the task suite and the task verdict use it;
  // the benchmark data sets are generated without it (their scenes stay as published).
  bool polyhedral_contacts = false;
};

struct PhysicsBody {
  const ObjectModel* model = nullptr;
  Pose table_from_object = Pose::Identity();
  bool dynamic = true;        // false: frozen where it is (already settled)
  bool upright_only = false;  // dynamic and may only turn about the table's z axis (3-DoF scenes)
};

// A resting contact found at the end of a simulation: `upper` rests on `lower` (-1 = the table)
// with `points` contact points whose normal points up (from lower to upper) by more than 0.3.
struct RestingContact {
  int upper = 0, lower = -1, points = 0;
  double up_weight = 0;  // sum over the points of the normal's z component
};

struct SettleResult {
  std::vector<Pose> table_from_object;  // one per body, in order
  std::vector<RestingContact> contacts;
  int steps = 0;
  bool at_rest = false;
};

// Simulates the bodies until all dynamic ones are at rest (or max_steps). Throws SRP_E_INVALID_ARG
// for a body without a model.
SettleResult settle(const std::vector<PhysicsBody>& bodies, const PhysicsOptions& options);

// Volume centroid of a closed mesh (falls back to the vertex mean for open or flat meshes).
Eigen::Vector3d mesh_centroid(const Mesh& mesh);

}  // namespace srp::sim
