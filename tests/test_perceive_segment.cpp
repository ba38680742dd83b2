// The segment detector on generated table-top frames: touching and neighbouring objects come apart
// into one proposal each (IoU >= 0.5 with the true visible boxes, the right label among the top
// k), and bad input gives a status with a message or fewer proposals with the reason.
#include "core/error.hpp"
#include "perceive/segment_detector.hpp"
#include "perceive/synthetic_scene.hpp"
#include "support/perceive_fixtures.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace srp {
namespace {

using test::on_table;
using test::tableware_catalog;
using test::vga_camera;

struct Framed {
  SyntheticFrame frame;
  Pose camera_from_table;
};

Framed frame_of(const std::vector<SceneObject>& objects, bool with_table = true) {
  const Pose cam = camera_from_table_looking_down(0.9, 50);
  return {render_synthetic_frame(tableware_catalog(), objects, vga_camera(), cam, 0.001, 0.0, 7, with_table), cam};
}

// Every true box is matched by exactly one proposal at IoU >= 0.5 carrying its label.
void expect_one_proposal_each(const SegmentResult& r, const SyntheticFrame& f) {
  ASSERT_EQ(r.kept.size(), f.detections.size()) << proposals_to_json(r);
  for (const Detection& truth : f.detections) {
    int matches = 0;
    for (const Proposal& p : r.kept)
      if (box_iou(p.box, truth.box) >= 0.5) {
        ++matches;
        EXPECT_TRUE(p.scores.count(truth.best_label())) << "label " << truth.best_label() << "\n" << proposals_to_json(r);
      }
    EXPECT_EQ(matches, 1) << "object " << truth.best_label() << "\n" << proposals_to_json(r);
  }
}

TEST(PerceiveSegment, TwoBoxesSideBySideComeApart) {
  const Framed f = frame_of({on_table(7, -0.055, 0.0, 90), on_table(7, 0.055, 0.0, 90)});
  const SegmentDetector d(tableware_catalog(), {});
  const SegmentResult fitted = d.segment(f.frame.depth, vga_camera(), std::nullopt);
  EXPECT_TRUE(fitted.table_fitted);
  expect_one_proposal_each(fitted, f.frame);
  const SegmentResult given = d.segment(f.frame.depth, vga_camera(), f.camera_from_table);
  EXPECT_FALSE(given.table_fitted);
  expect_one_proposal_each(given, f.frame);
  for (const Proposal& p : given.kept) {  // the box's 6 cm height, seen whole
    EXPECT_NEAR(p.extent[0], 0.06, 0.01);
    EXPECT_GT(p.extent[1], 0.09);
  }
}

TEST(PerceiveSegment, MugAgainstBowlComeApart) {
  // The mug's body touches the bowl's rim from the side (bowl radius 0.08, mug radius 0.04).
  const Framed f = frame_of({on_table(3, 0.0, 0.0, 0), on_table(4, 0.12, 0.0, 180)});
  const SegmentDetector d(tableware_catalog(), {});
  expect_one_proposal_each(d.segment(f.frame.depth, vga_camera(), f.camera_from_table), f.frame);
}

TEST(PerceiveSegment, NoTableInViewIsNoSolution) {
  const Framed f = frame_of({on_table(7, 0.0, 0.0, 0)}, false);
  const SegmentDetector d(tableware_catalog(), {});
  try {
    d.segment(f.frame.depth, vga_camera(), std::nullopt);
    FAIL() << "expected SRP_E_NO_SOLUTION";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), SRP_E_NO_SOLUTION);
    EXPECT_NE(std::string(e.what()).find("table"), std::string::npos) << e.what();
  }
}

TEST(PerceiveSegment, AllZeroDepthIsNoSolution) {
  const DepthImage zeros(640, 480, 0.f);
  const SegmentDetector d(tableware_catalog(), {});
  EXPECT_THROW(d.segment(zeros, vga_camera(), std::nullopt), Error);
  // With the table given there is nothing above it: no proposals, no error.
  const SegmentResult r = d.segment(zeros, vga_camera(), camera_from_table_looking_down(0.9, 50));
  EXPECT_TRUE(r.kept.empty());
  EXPECT_TRUE(r.dropped.empty());
}

TEST(PerceiveSegment, TwoHundredBlobsAreBoundedWithReasons) {
  // 200 columns 3 cm tall on a grid: each is one region; at most max_proposals are kept and the
  // others are dropped, each with its reason.
  const Framed f = frame_of({});
  DepthImage depth = f.frame.depth;
  const Camera cam = vga_camera();
  for (int k = 0; k < 200; ++k) {
    const int cx = 20 + (k % 20) * 31, cy = 60 + (k / 20) * 40;
    for (int y = cy; y < cy + 12; ++y)
      for (int x = cx; x < cx + 12; ++x) depth.at(x, y) -= 0.04f;
  }
  SegmentOptions o;
  o.max_proposals = 16;
  o.min_pixels = 100;
  const SegmentDetector d(tableware_catalog(), o);
  const auto t0 = std::chrono::steady_clock::now();
  const SegmentResult r = d.segment(depth, cam, f.camera_from_table);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LE(r.kept.size(), 16u);
  EXPECT_GE(r.kept.size() + r.dropped.size(), 150u);
  for (const Proposal& p : r.dropped) EXPECT_FALSE(p.dropped.empty());
  EXPECT_LT(s, 30.0);  // a bound against runaway work, not a timing target
}

TEST(PerceiveSegment, OneObjectCatalogLabelsOnlyIt) {
  Catalog one;
  one.objects.push_back(*tableware_catalog().find(7));
  const Framed f = frame_of({on_table(7, 0.0, 0.0, 20), on_table(3, 0.2, 0.05, 0)});
  const SegmentDetector d(one, {});
  const SegmentResult r = d.segment(f.frame.depth, vga_camera(), f.camera_from_table);
  ASSERT_GE(r.kept.size(), 1u);
  for (const Proposal& p : r.kept) {
    ASSERT_EQ(p.scores.size(), 1u);
    EXPECT_EQ(p.scores.begin()->first, 7);
  }
}

TEST(PerceiveSegment, OptionsAreChecked) {
  SegmentOptions o;
  o.top_k = 0;
  EXPECT_THROW(SegmentDetector(tableware_catalog(), o), Error);
  o = {};
  o.concave_angle_deg = 180;
  EXPECT_THROW(SegmentDetector(tableware_catalog(), o), Error);
  EXPECT_THROW(SegmentDetector(Catalog{}, {}), Error);
}

}  // namespace
}  // namespace srp
