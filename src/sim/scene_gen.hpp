// Random tabletop scenes, physically settled. Objects are drawn from a catalog without repetition,
// dropped onto the table (standing, or lying in whatever resting pose they fall into), some of
// them onto convex supporters (catalog support "on") or into containers ("in"), and settled with
// Bullet (sim/physics.hpp) in two stages: first everything that rests on the table, then, with
// those frozen, everything dropped onto or into them. A scene is accepted only when everything
// came to rest on the table, FCL finds no interpenetration deeper than `max_penetration` and every
// object is supported; otherwise it is drawn again (from the same random stream, so the result is
// still a function of the seed).
//
// The support relations written as ground truth come from the resting contacts of the final
// state, not from the intention: an object meant for the bowl that bounced onto the table is
// recorded on the table.
#pragma once

#include "core/pose.hpp"
#include "model/catalog.hpp"
#include "sim/physics.hpp"
#include "sim/rng.hpp"

#include <string>
#include <vector>

namespace srp::sim {

enum class PoseMode {
  Upright,    // standing on the table, turned only about z (3-DoF scenes); no stacking
  Arbitrary,  // standing or lying in an arbitrary resting pose; stacks and containers
};

struct SceneSpec {
  int object_count = 4;           // objects in the scene, the tray included in tray scenes
  PoseMode mode = PoseMode::Arbitrary;
  bool tray_scene = false;        // a tray (the largest "in" object) with the others in/on/near it
  double stack_probability = 0.45;  // Arbitrary: chance that an object is put on/in a supporter
  double standing_probability = 0.35;  // Arbitrary: chance that a table-level object starts upright
  double spread = 0.16;           // radius of the region where table-level objects are dropped
  double gap = 0.004;             // minimum clearance between drop footprints (metres)
  double max_penetration = 0.001; // acceptance: FCL penetration depth, metres
  double support_tolerance = 0.003;  // acceptance: contact distance that counts as resting on
  int max_attempts = 40;
};

struct PlacedObject {
  int object_id = 0;
  Pose table_from_object = Pose::Identity();
  int parent = -1;            // index into GeneratedScene::objects; -1 = the table
  std::string relation = "on";  // "on" or "in" (in: the parent's catalog support is "in")
};

struct GeneratedScene {
  std::vector<PlacedObject> objects;
  int attempts = 0;            // draws until accepted
  int physics_steps = 0;       // of the accepted draw, both stages
  double max_penetration = 0;  // FCL, metres, of the accepted draw
};

// Throws SRP_E_INVALID_ARG when object_count < 1 or exceeds the catalog's size (naming both), when
// a tray scene's catalog has no "in" object, and SRP_E_NO_SOLUTION when no draw is accepted within
// max_attempts.
GeneratedScene generate_scene(const Catalog& catalog, const SceneSpec& spec, Rng& rng,
                              const PhysicsOptions& physics = {});

// A rotation uniformly distributed on SO(3) (Shoemake's method).
Eigen::Matrix3d random_rotation(Rng& rng);

}  // namespace srp::sim
