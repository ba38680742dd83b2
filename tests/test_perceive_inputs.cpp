// Perception inputs: the detections JSON and its validation, candidates and the hypothesis count,
// the table plane, the likelihood's per-pixel definition.
#include "core/error.hpp"
#include "model/tableware.hpp"
#include "perceive/detections.hpp"
#include "perceive/hypotheses.hpp"
#include "perceive/likelihood.hpp"
#include "perceive/synthetic_scene.hpp"
#include "perceive/table_plane.hpp"
#include "support/perceive_fixtures.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

namespace srp {
namespace {

template <class F>
std::string error_of(F&& f, srp_status* code = nullptr) {
  try {
    f();
  } catch (const Error& e) {
    if (code) *code = e.code();
    return e.what();
  }
  return "";
}

TEST(PerceiveDetections, JsonRoundTripBothForms) {
  const std::string text = R"({"detections": [
      {"bbox": [10, 20, 30.5, 40], "scores": {"6": 0.9, "3": 0.1}},
      {"bbox": [100, 50, 20, 20], "label": 4, "score": 0.7},
      {"bbox": [1, 2, 3, 4], "label": 2, "comment": "score defaults to 1"}]})";
  const auto d = parse_detections_json(text, "det.json");
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].box.w, 31);  // rounded outwards
  EXPECT_EQ(d[0].best_label(), 6);
  EXPECT_DOUBLE_EQ(d[0].best_score(), 0.9);
  EXPECT_EQ(d[1].best_label(), 4);
  EXPECT_DOUBLE_EQ(d[2].best_score(), 1.0);
  const auto again = parse_detections_json(detections_to_json(d), "again");
  ASSERT_EQ(again.size(), 3u);
  EXPECT_EQ(again[0].scores, d[0].scores);
  EXPECT_EQ(again[0].box.w, 31);
}

TEST(PerceiveDetections, MalformedAndInvalidNameTheField) {
  srp_status code = SRP_OK;
  EXPECT_NE(error_of([] { parse_detections_json(R"({"detections": [{"bbox": [1, 2, 3]}]})", "d.json"); }, &code)
                .find("d.json: detections[0].bbox"),
            std::string::npos);
  EXPECT_EQ(code, SRP_E_FORMAT);
  EXPECT_NE(error_of([] { parse_detections_json(R"({"detections": [{"bbox": [1, 2, 3, 4], "labl": 3}]})", "d.json"); })
                .find("unknown key \"labl\""),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_detections_json(R"({"detections": [{"bbox": [1, 2, 3, 4], "scores": {"x": 1}}]})", "d.json"); })
                .find("detections[0].scores"),
            std::string::npos);
  const Catalog cat = make_tableware();
  auto validate = [&](Detection d) {
    std::vector<Detection> v{d};
    validate_detections(v, 640, 480, cat);
    return v[0];
  };
  Detection ok;
  ok.box = {-10, 470, 50, 50};
  ok.scores[3] = 0.5;
  const Detection clipped = validate(ok);
  EXPECT_EQ(clipped.box.x, 0);
  EXPECT_EQ(clipped.box.w, 40);
  EXPECT_EQ(clipped.box.h, 10);
  Detection outside = ok;
  outside.box = {700, 10, 20, 20};
  EXPECT_NE(error_of([&] { validate(outside); }, &code).find("detections[0].bbox"), std::string::npos);
  EXPECT_EQ(code, SRP_E_INVALID_ARG);
  Detection unknown = ok;
  unknown.scores[99] = 0.1;
  EXPECT_NE(error_of([&] { validate(unknown); }, &code).find("object id 99"), std::string::npos);
  EXPECT_EQ(code, SRP_E_NOT_FOUND);
  Detection nan = ok;
  nan.scores[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of([&] { validate(nan); }, &code).find("detections[0].scores[3]: score is not finite"), std::string::npos);
  EXPECT_EQ(code, SRP_E_INVALID_ARG);
}

std::vector<Candidate> candidates(int m) {
  std::vector<Detection> d(static_cast<size_t>(m));
  for (int i = 0; i < m; ++i) {
    d[size_t(i)].box = {10 * i, 0, 10, 10};
    d[size_t(i)].scores[1 + i % 7] = 0.1 * (i % 5) + 0.01 * i;
  }
  return make_candidates(d);
}

TEST(PerceiveHypotheses, CountIsBinomialOrOne) {
  EXPECT_EQ(binomial(4, 3), 4u);
  EXPECT_EQ(binomial(10, 4), 210u);
  EXPECT_EQ(binomial(200, 100), UINT64_MAX);  // saturates
  EXPECT_EQ(enumerate_hypotheses(candidates(4), 3, 1000).size(), 4u);
  EXPECT_EQ(enumerate_hypotheses(candidates(6), 2, 1000).size(), 15u);
  EXPECT_EQ(enumerate_hypotheses(candidates(10), 4, 1000).size(), 210u);
  EXPECT_EQ(enumerate_hypotheses(candidates(5), 5, 1000).size(), 1u);
  const auto few = enumerate_hypotheses(candidates(3), 5, 1000);  // N_c > m: one with all m
  ASSERT_EQ(few.size(), 1u);
  EXPECT_EQ(few[0].size(), 3u);
  // Every hypothesis is ordered by decreasing confidence and the set is all distinct subsets.
  const auto c = candidates(6);
  const auto hs = enumerate_hypotheses(c, 3, 1000);
  std::set<std::set<int>> seen;
  for (const auto& h : hs) {
    for (size_t k = 1; k < h.size(); ++k) EXPECT_GE(c[size_t(h[k - 1])].confidence, c[size_t(h[k])].confidence);
    seen.insert(std::set<int>(h.begin(), h.end()));
  }
  EXPECT_EQ(seen.size(), 20u);
  srp_status code = SRP_OK;
  EXPECT_NE(error_of([] { enumerate_hypotheses(candidates(30), 10, 1000); }, &code).find("max_hypotheses = 1000"),
            std::string::npos);
  EXPECT_EQ(code, SRP_E_INVALID_ARG);
  EXPECT_NE(error_of([] { enumerate_hypotheses(candidates(3), 0, 1000); }).find("n_objects"), std::string::npos);
}

TEST(PerceiveTablePlane, RecoversTheSyntheticTable) {
  const Camera cam = test::vga_camera();
  const Pose cft = camera_from_table_looking_down(0.9, 50);
  const Catalog cat = make_tableware();
  SceneObject bowl;
  bowl.object_id = 3;
  const SyntheticFrame f = render_synthetic_frame(cat, {bowl}, cam, cft, 0.002, 0.02, 3);
  const TablePlane p = fit_table_plane(f.depth, cam);
  std::printf("normal %.5f %.5f %.5f true %.5f %.5f %.5f inliers %.3f\n", p.camera_from_table(0, 2), p.camera_from_table(1, 2), p.camera_from_table(2, 2), cft(0, 2), cft(1, 2), cft(2, 2), p.inlier_fraction);
  const Eigen::Vector3d n = p.camera_from_table.linear().col(2), n_true = cft.linear().col(2);
  EXPECT_GT(n.dot(n_true), std::cos(1.0 * 3.14159265 / 180));  // within 1 degree, same orientation
  // The fitted origin lies on the true plane (within 2 mm).
  EXPECT_LT(std::abs(n_true.dot(p.camera_from_table.translation() - cft.translation())), 0.002);
  EXPECT_GT(p.inlier_fraction, 0.5);
  srp_status code = SRP_OK;
  error_of([&] { fit_table_plane(DepthImage(640, 480, 0.f), cam); }, &code);
  EXPECT_EQ(code, SRP_E_NO_SOLUTION);
  error_of([&] { fit_table_plane(DepthImage(320, 240, 1.f), cam); }, &code);
  EXPECT_EQ(code, SRP_E_INVALID_ARG);
}

TEST(PerceiveLikelihood, PixelCostsFollowTheDocumentedDefinition) {
  DepthImage depth(4, 1, 0.f);
  depth.at(0, 0) = 1.0f;  // observed, rendered 1.005 -> |dz| * ray
  depth.at(1, 0) = 1.0f;  // observed, rendered far behind -> tau
  depth.at(2, 0) = 1.0f;  // observed, nothing rendered -> tau
  // pixel 3: no observation, rendered -> tau / 4
  Camera cam;
  cam.fx = cam.fy = 100;
  cam.cx = 1.5;
  cam.cy = 0;
  cam.width = 4;
  cam.height = 1;
  const RoiView v = make_roi_view(depth, cam, Box{0, 0, 4, 1}, 4, 1);
  const float rendered[4] = {1.005f, 1.5f, 0.f, 2.f};
  LikelihoodParams p;
  p.truncation = 0.02f;
  const double ray0 = std::sqrt(1.0 + 0.015 * 0.015);
  const double expect = (0.005 * ray0 + 0.02 + 0.02 + 0.005) / 4;
  EXPECT_NEAR(roi_cost(v, rendered, p), expect, 1e-6);
}

}  // namespace
}  // namespace srp
