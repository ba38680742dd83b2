// Settled scenes: physically valid (FCL on the real meshes), every object supported, relations
// consistent with the geometry, deterministic, and the bad-input errors.
#include "core/error.hpp"
#include "model/tableware.hpp"
#include "sim/contact_check.hpp"
#include "sim/scene_gen.hpp"

#include <gtest/gtest.h>

#include <set>

namespace srp {
namespace {

std::vector<const ObjectModel*> models_of(const Catalog& c, const sim::GeneratedScene& s) {
  std::vector<const ObjectModel*> m;
  for (const auto& o : s.objects) m.push_back(c.find(o.object_id));
  return m;
}
std::vector<Pose> poses_of(const sim::GeneratedScene& s) {
  std::vector<Pose> p;
  for (const auto& o : s.objects) p.push_back(o.table_from_object);
  return p;
}

TEST(SimScene, ArbitrarySceneIsSettledWithoutInterpenetration) {
  const Catalog catalog = make_tableware();
  sim::SceneSpec spec;
  spec.object_count = 5;
  spec.mode = sim::PoseMode::Arbitrary;
  spec.stack_probability = 0.9;
  sim::Rng rng(7);
  const sim::GeneratedScene scene = sim::generate_scene(catalog, spec, rng);
  ASSERT_EQ(scene.objects.size(), 5u);
  // An independent FCL check on the full meshes.
  sim::ContactChecker checker;
  const auto models = models_of(catalog, scene);
  const auto poses = poses_of(scene);
  const sim::PenetrationReport pen = checker.max_penetration(models, poses);
  EXPECT_LE(pen.max_depth, 0.001) << "objects " << pen.first << " and " << pen.second;
  const auto supported = checker.supported(models, poses, 0.003);
  for (size_t i = 0; i < supported.size(); ++i) EXPECT_TRUE(supported[i]) << "object " << i;
  // Each recorded relation is geometric truth: on the table means its lowest point is at z = 0,
  // on/in a parent means it touches that parent.
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    if (o.parent < 0) {
      EXPECT_LE(sim::lowest_point(*models[i], poses[i]), 0.003) << "object " << i;
    } else {
      EXPECT_LE(checker.distance(*models[i], poses[i], *models[size_t(o.parent)], poses[size_t(o.parent)]), 0.003);
      EXPECT_EQ(o.relation, models[size_t(o.parent)]->support == Support::In ? "in" : "on");
    }
  }
  std::set<int> ids;
  for (const auto& o : scene.objects) ids.insert(o.object_id);
  EXPECT_EQ(ids.size(), scene.objects.size()) << "objects are distinct";
}

TEST(SimScene, UprightSceneStaysUpright) {
  const Catalog catalog = make_tableware();
  sim::SceneSpec spec;
  spec.object_count = 4;
  spec.mode = sim::PoseMode::Upright;
  sim::Rng rng(3);
  const sim::GeneratedScene scene = sim::generate_scene(catalog, spec, rng);
  for (const auto& o : scene.objects) {
    EXPECT_GT(o.table_from_object.linear()(2, 2), 0.9999) << "object " << o.object_id;
    EXPECT_EQ(o.parent, -1);
    EXPECT_NEAR(sim::lowest_point(*catalog.find(o.object_id), o.table_from_object), 0.0, 0.003);
  }
}

TEST(SimScene, TraySceneHasThingsInTheTray) {
  const Catalog catalog = make_tableware();
  sim::SceneSpec spec;
  spec.object_count = 5;
  spec.tray_scene = true;
  int in_tray = 0;
  for (uint64_t seed = 1; seed <= 2; ++seed) {
    sim::Rng rng(seed);
    const sim::GeneratedScene scene = sim::generate_scene(catalog, spec, rng);
    EXPECT_EQ(scene.objects[0].object_id, 1);  // the tray
    for (const auto& o : scene.objects)
      if (o.parent == 0 && o.relation == "in") ++in_tray;
  }
  EXPECT_GE(in_tray, 1);
}

TEST(SimScene, SameSeedSameScene) {
  const Catalog catalog = make_tableware();
  sim::SceneSpec spec;
  spec.object_count = 4;
  sim::Rng a(11), b(11);
  const auto sa = sim::generate_scene(catalog, spec, a);
  const auto sb = sim::generate_scene(catalog, spec, b);
  ASSERT_EQ(sa.objects.size(), sb.objects.size());
  for (size_t i = 0; i < sa.objects.size(); ++i) {
    EXPECT_EQ(sa.objects[i].object_id, sb.objects[i].object_id);
    EXPECT_TRUE(sa.objects[i].table_from_object.matrix() == sb.objects[i].table_from_object.matrix());
  }
}

TEST(SimScene, BadCounts) {
  const Catalog catalog = make_tableware();
  sim::SceneSpec spec;
  sim::Rng rng(1);
  spec.object_count = 0;
  EXPECT_THROW(sim::generate_scene(catalog, spec, rng), Error);
  spec.object_count = 8;
  try {
    sim::generate_scene(catalog, spec, rng);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), SRP_E_INVALID_ARG);
    EXPECT_NE(std::string(e.what()).find("7 objects"), std::string::npos) << e.what();
  }
}

TEST(SimRng, NormalHasUnitMomentsAndIsReproducible) {
  sim::Rng rng(5);
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sq += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sq / n, 1.0, 0.01);
  sim::Rng a(9), b(9);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.normal(), b.normal());
  for (int i = 0; i < 1000; ++i) {
    const int k = a.uniform_int(2, 6);
    EXPECT_GE(k, 2);
    EXPECT_LE(k, 6);
  }
}

}  // namespace
}  // namespace srp
