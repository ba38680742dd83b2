// Scene graphs from hand-built scenes: stacks, containers, lying boxes, near misses, proximity,
// the table fallback, outputs and bad input.
#include "core/error.hpp"
#include "plan_fixtures.hpp"
#include "scene/graph_output.hpp"
#include "scene/scene_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

using namespace srp;
using namespace srp::scene;
using srp::test::TableScene;

namespace {

bool has(const SceneGraph& g, const std::string& rel) {
  const auto r = g.relation_strings();
  return std::find(r.begin(), r.end(), rel) != r.end();
}

std::string all(const SceneGraph& g) {
  std::string s;
  for (const auto& r : g.relation_strings()) s += r + " ";
  for (const auto& n : g.notes) s += "| " + n;
  return s;
}

SceneGraphOptions no_near() {
  SceneGraphOptions o;
  o.near.enabled = false;
  return o;
}

}  // namespace

TEST(SceneGraph, StackThreeHigh) {
  const Catalog c = test::make_test_catalog();
  TableScene t(c);
  t.add(7, 0, 0, 0).add(2, 0.01, 0, 0.06).add(3, 0.0, 0.02, 0.075);
  const SceneGraph g = build_scene_graph(c, t.scene, no_near());
  EXPECT_TRUE(has(g, "on(box,table)")) << all(g);
  EXPECT_TRUE(has(g, "on(plate,box)")) << all(g);
  EXPECT_TRUE(has(g, "on(bowl,plate)")) << all(g);
  EXPECT_TRUE(has(g, "clear(bowl)"));
  EXPECT_FALSE(has(g, "clear(plate)"));
  EXPECT_FALSE(has(g, "clear(box)"));
  EXPECT_EQ(g.edges.size(), 3u);
  EXPECT_FALSE(g.table_estimated);
  EXPECT_NEAR(g.geometry[2].z_min, 0.075, 1e-6);
}

TEST(SceneGraph, MugInBowlOnTray) {
  const Catalog c = test::make_test_catalog();
  TableScene t(c);
  t.add(1, 0, 0, 0).add(3, 0.05, 0.0, 0.005).add(4, 0.05, 0.0, 0.010);
  const SceneGraph g = build_scene_graph(c, t.scene, no_near());
  EXPECT_TRUE(has(g, "in(bowl,tray)")) << all(g);
  EXPECT_TRUE(has(g, "in(mug,bowl)")) << all(g);
  EXPECT_FALSE(has(g, "in(mug,tray)")) << all(g);
  EXPECT_TRUE(has(g, "on(tray,table)")) << all(g);
  EXPECT_NEAR(g.edges[2].distance, 0.0, 1e-4);  // mug touches the bowl's floor
}

TEST(SceneGraph, LyingBoxOnBox) {
  const Catalog c = test::make_test_catalog();
  TableScene t(c);
  // The book lies on its side: rotated 90 degrees about x, its y axis points up (axis-aligned).
  const Eigen::Matrix3d lying = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  t.add(7, 0, 0, 0).add(8, 0.01, 0.0, 0.06, lying);
  const SceneGraph g = build_scene_graph(c, t.scene, no_near());
  EXPECT_TRUE(g.geometry[1].axis_aligned);
  EXPECT_NEAR(g.geometry[1].height(), 0.05, 1e-6);
  EXPECT_TRUE(has(g, "on(book,box)")) << all(g);
  // The same book lying on the table is on the table.
  TableScene t2(c);
  t2.add(7, 0, 0, 0).add(8, 0.3, 0.0, 0.0, lying);
  EXPECT_TRUE(has(build_scene_graph(c, t2.scene, no_near()), "on(book,table)"));
}

TEST(SceneGraph, TiltedObjectLeaningIsResolvedByContact) {
  const Catalog c = test::make_test_catalog();
  TableScene t(c);
  // A can tilted by 30 degrees resting on the table (no axis aligned: a support candidate per the
  // paper's heuristic 2); no supporter touches it and its bottom is on the table.
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitY()).toRotationMatrix();
  t.add(2, 0, 0, 0).add(6, 0.3, 0.0, 0.0, tilt);
  const SceneGraph g = build_scene_graph(c, t.scene, no_near());
  EXPECT_FALSE(g.geometry[1].axis_aligned);
  EXPECT_TRUE(has(g, "on(can,table)")) << all(g);
}

TEST(SceneGraph, CloseButNotTouchingIsNotOn) {
  const Catalog c = test::make_test_catalog();
  {  // hovering 3 cm above the plate: overlapping footprints, no contact -> unsupported
    TableScene t(c);
    t.add(2, 0, 0, 0).add(4, 0, 0, 0.045);
    const SceneGraph g = build_scene_graph(c, t.scene, no_near());
    EXPECT_FALSE(has(g, "on(mug,plate)")) << all(g);
    EXPECT_FALSE(g.nodes[2].supported);
    ASSERT_EQ(g.notes.size(), 1u);
    EXPECT_NE(g.notes[0].find("mug"), std::string::npos);
    EXPECT_TRUE(has(g, "clear(plate)"));
  }
  {  // 4 mm above the plate (estimation noise, within the 1 cm contact tolerance) -> on the plate
    TableScene t(c);
    t.add(2, 0, 0, 0).add(4, 0, 0, 0.019);
    EXPECT_TRUE(has(build_scene_graph(c, t.scene, no_near()), "on(mug,plate)"));
  }
  {  // beside the plate, 5 mm gap, on the table: never on the plate
    TableScene t(c);
    t.add(2, 0, 0, 0).add(4, 0.11 + 0.04 + 0.005, 0, 0);
    const SceneGraph g = build_scene_graph(c, t.scene, no_near());
    EXPECT_TRUE(has(g, "on(mug,table)")) << all(g);
    EXPECT_TRUE(has(g, "on(plate,table)")) << all(g);
  }
  {  // a tighter contact tolerance rejects the 4 mm gap
    TableScene t(c);
    t.add(2, 0, 0, 0).add(4, 0, 0, 0.019);
    SceneGraphOptions o = no_near();
    o.contact_tolerance = 0.002;
    EXPECT_FALSE(has(build_scene_graph(c, t.scene, o), "on(mug,plate)"));
  }
}

TEST(SceneGraph, TableFallbackWithoutCameraFromTable) {
  const Catalog c = test::make_test_catalog();
  TableScene t(c);
  t.add(1, 0, 0, 0).add(2, 0.3, 0, 0).add(3, 0.3, 0.0, 0.015).add(4, 0.05, 0.0, 0.005);
  Scene s = t.scene;
  s.camera_from_table.reset();
  const SceneGraph a = build_scene_graph(c, t.scene, no_near());
  const SceneGraph b = build_scene_graph(c, s, no_near());
  EXPECT_TRUE(b.table_estimated);
  EXPECT_EQ(a.relation_strings(), b.relation_strings()) << all(a) << "\n" << all(b);
  EXPECT_TRUE(has(b, "on(bowl,plate)"));
  EXPECT_TRUE(has(b, "in(mug,tray)"));
  // The estimated plane is the true one: up axis and height agree to 1e-6.
  EXPECT_NEAR(b.camera_from_table.linear().col(2).dot(test::test_camera_from_table().linear().col(2)), 1.0, 1e-9);
}

TEST(SceneGraph, NearByDistanceAndDeclared) {
  const Catalog c = test::make_test_catalog();
  TableScene t(c);
  t.add(3, 0, 0, 0).add(4, 0.13, 0, 0).add(6, 0.6, 0, 0);  // mug next to the bowl, can far away
  const SceneGraph g = build_scene_graph(c, t.scene);
  EXPECT_TRUE(has(g, "has(bowl,v_bowl_mug)")) << all(g);
  EXPECT_TRUE(has(g, "in(v_bowl_mug,mug)")) << all(g);
  EXPECT_FALSE(has(g, "has(bowl,v_bowl_can)")) << all(g);
  EXPECT_EQ(g.nodes.size(), 5u);  // table, 3 objects, 1 virtual
  SceneGraphOptions o;
  o.near.declared = {{3, 6}};
  o.near.distance_factor = 0.5;  // too strict for the mug now
  const SceneGraph h = build_scene_graph(c, t.scene, o);
  EXPECT_TRUE(has(h, "in(v_bowl_can,can)")) << all(h);
  EXPECT_FALSE(has(h, "in(v_bowl_mug,mug)")) << all(h);
}

TEST(SceneGraph, NearUsesCatalogRegion) {
  Catalog c = test::make_test_catalog();
  ProximityRegion r;
  r.shape = ProximityRegion::Shape::Box;
  r.size = Eigen::Vector3d(0.2, 0.6, 0.2);  // a long strip along y, not x
  c.objects[2].proximity = r;                // the bowl
  TableScene t(c);
  t.add(3, 0, 0, 0).add(4, 0.0, 0.25, 0).add(5, 0.16, 0, 0);
  const SceneGraph g = build_scene_graph(c, t.scene);
  EXPECT_TRUE(has(g, "in(v_bowl_mug,mug)")) << all(g);  // 25 cm away but inside the strip
  EXPECT_FALSE(has(g, "in(v_bowl_cup,cup)")) << all(g); // 16 cm away, outside the strip
}

TEST(SceneGraph, StackedObjectsAreNotNear) {
  const Catalog c = test::make_test_catalog();
  TableScene t(c);
  t.add(2, 0, 0, 0).add(3, 0, 0, 0.015).add(4, 0.0, 0.0, 0.020);
  const SceneGraph g = build_scene_graph(c, t.scene);
  EXPECT_TRUE(has(g, "in(mug,bowl)")) << all(g);
  for (const auto& n : g.nodes) EXPECT_NE(n.kind, GraphNode::Kind::Virtual) << all(g);
}

TEST(SceneGraph, JsonAndDot) {
  const Catalog c = test::make_test_catalog();
  TableScene t(c);
  t.add(3, 0, 0, 0).add(4, 0.13, 0, 0).add(2, 0.4, 0, 0).add(5, 0.4, 0, 0.015);
  const SceneGraph g = build_scene_graph(c, t.scene);
  const auto j = graph_to_json(g);
  EXPECT_EQ(j["nodes"].size(), g.nodes.size());
  EXPECT_EQ(j["edges"].size(), g.edges.size());
  EXPECT_EQ(j["nodes"][0]["kind"], "table");
  EXPECT_EQ(j["relations"].size(), g.relation_strings().size());
  const std::string dot = graph_to_dot(g);
  EXPECT_EQ(dot.rfind("digraph scene {", 0), 0u);
  EXPECT_NE(dot.find("n4 -> n3 [label=\"on\"]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("style=dashed"), std::string::npos);
}

TEST(SceneGraph, BadInput) {
  const Catalog c = test::make_test_catalog();
  {
    TableScene t(c);
    t.add(2, 0, 0, 0).add(2, 0.3, 0, 0);
    try {
      build_scene_graph(c, t.scene);
      FAIL();
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), SRP_E_INVALID_ARG);
      EXPECT_NE(std::string(e.what()).find("objects[1]"), std::string::npos) << e.what();
    }
  }
  {
    TableScene t(c);
    t.add(2, 0, 0, 0);
    t.scene.objects[0].camera_from_object.translation().x() = std::nan("");
    try {
      build_scene_graph(c, t.scene);
      FAIL();
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), SRP_E_INVALID_ARG);
      EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
    }
  }
  {
    TableScene t(c);
    t.add(2, 0, 0, 0);
    t.scene.objects[0].object_id = 99;
    try {
      build_scene_graph(c, t.scene);
      FAIL();
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), SRP_E_NOT_FOUND);
      EXPECT_NE(std::string(e.what()).find("99"), std::string::npos) << e.what();
    }
  }
  SceneGraphOptions o;
  o.contact_tolerance = -1;
  EXPECT_THROW(build_scene_graph(c, Scene{}, o), Error);
  // An empty scene is a table alone.
  EXPECT_EQ(build_scene_graph(c, TableScene(c).scene).nodes.size(), 1u);
}

TEST(SceneGraph, TwentyObjectsQuickly) {
  const Catalog c = test::make_test_catalog();
  // 20 objects: a grid of plates, each with a block on it, plus containers.
  Catalog big = c;
  for (int i = 0; i < 20; ++i)
    big.objects.push_back(test::make_model(100 + i, "thing", test::box_mesh(0.05f, 0.05f, 0.05f + 0.001f * i),
                                           i % 3 == 0 ? Support::On : Support::None));
  TableScene t(big);
  for (int i = 0; i < 20; ++i) {
    const double x = 0.12 * (i % 5), y = 0.12 * (i / 5);
    const bool stacked = i % 3 == 1;  // on the previous (supporter) object
    t.add(100 + i, stacked ? 0.12 * ((i - 1) % 5) : x, stacked ? 0.12 * ((i - 1) / 5) + 0.6 : y,
          stacked ? 0.05 + 0.001 * (i - 1) : 0.0);
    if (stacked) t.scene.objects[size_t(i) - 1].camera_from_object =
        test::test_camera_from_table() * Eigen::Translation3d(0.12 * ((i - 1) % 5), 0.12 * ((i - 1) / 5) + 0.6, 0);
  }
  build_scene_graph(big, t.scene);  // warm-up
  const auto t0 = std::chrono::steady_clock::now();
  const SceneGraph g = build_scene_graph(big, t.scene);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  int stacked = 0;
  for (const auto& e : g.edges) stacked += e.relation == Relation::On && e.to != 0;
  EXPECT_EQ(stacked, 7) << all(g);
  EXPECT_LT(ms, 50.0);  // the bench asserts the 10 ms target; this guards against gross regressions
}
