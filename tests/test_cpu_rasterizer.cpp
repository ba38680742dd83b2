// The CPU rasterizer against analytic geometry: ray-box and ray-sphere depth and coverage,
// compositing, culling, near-plane clipping, ROI consistency, thread invariance, watertightness.
#include "render/cpu_rasterizer.hpp"

#include "core/error.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace {

using srp::Camera;
using srp::Mesh;
using srp::Rasterizer;
using srp::RenderItem;

Camera lmo_camera() {
  Camera c;
  c.fx = 572.4;
  c.fy = 573.6;
  c.cx = 325.3;
  c.cy = 242.0;
  c.width = 640;
  c.height = 480;
  return c;
}

struct Image {
  std::vector<float> depth;
  std::vector<int32_t> labels;
  int width = 0, height = 0;
  explicit Image(const Camera& c)
      : depth(size_t(c.width) * c.height, 0.f), labels(depth.size(), -1), width(c.width), height(c.height) {}
  float z(int x, int y) const { return depth[size_t(y) * width + x]; }
  int32_t label(int x, int y) const { return labels[size_t(y) * width + x]; }
};

Image render(const Camera& cam, const std::vector<RenderItem>& items) {
  Image img(cam);
  Rasterizer r;
  r.rasterize(cam, items.data(), items.size(), img.depth.data(), img.labels.data());
  return img;
}

Eigen::Isometry3f make_pose(float rx, float ry, float rz, Eigen::Vector3f t) {
  Eigen::Isometry3f p = Eigen::Isometry3f::Identity();
  p.linear() = (Eigen::AngleAxisf(rx, Eigen::Vector3f::UnitX()) * Eigen::AngleAxisf(ry, Eigen::Vector3f::UnitY()) *
                Eigen::AngleAxisf(rz, Eigen::Vector3f::UnitZ()))
                   .toRotationMatrix();
  p.translation() = t;
  return p;
}

// The camera ray through pixel (x, y), scaled so that its z component is 1 (ray parameter = depth).
Eigen::Vector3d pixel_ray(const Camera& c, int x, int y) { return {(x - c.cx) / c.fx, (y - c.cy) / c.fy, 1.0}; }

// Depth where the camera ray of (x, y) enters the box [-h, h]^3 posed by `pose`, or -1 on a miss.
double ray_box(const Camera& c, const Eigen::Isometry3f& pose, double h, int x, int y) {
  const Eigen::Isometry3d inv = pose.cast<double>().inverse();
  const Eigen::Vector3d o = inv.translation();
  const Eigen::Vector3d d = inv.linear() * pixel_ray(c, x, y);
  double t0 = -1e30, t1 = 1e30;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (std::abs(o[a]) > h) return -1;
      continue;
    }
    double ta = (-h - o[a]) / d[a], tb = (h - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return (t0 <= t1 && t0 > 0) ? t0 : -1;
}

// Depth where the ray of (x, y) enters the sphere of radius r at `centre`, or -1.
double ray_sphere(const Camera& c, const Eigen::Vector3d& centre, double r, int x, int y) {
  const Eigen::Vector3d d = pixel_ray(c, x, y);
  const double b = d.dot(centre), a = d.squaredNorm(), k = centre.squaredNorm() - r * r;
  const double disc = b * b - a * k;
  if (disc < 0) return -1;
  return (b - std::sqrt(disc)) / a;
}

void expect_cube_matches_analytic(const Camera& cam, const Eigen::Isometry3f& pose, float side) {
  const Mesh cube = srp::test::make_cube(side);
  const Image img = render(cam, {{&cube, pose, 3}});
  const double h = side / 2.0, eps = 1e-6;  // boundary-exact band: 1 um on the half-size
  int checked = 0, uncertain = 0, depth_checked = 0;
  double max_dz = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const bool hit_in = ray_box(cam, pose, h - eps, x, y) > 0;
      const bool hit_out = ray_box(cam, pose, h + eps, x, y) > 0;
      const bool drawn = img.z(x, y) > 0;
      if (hit_in != hit_out) {
        ++uncertain;
        continue;
      }
      ++checked;
      ASSERT_EQ(drawn, hit_in) << "pixel " << x << "," << y;
      if (drawn) {
        ASSERT_EQ(img.label(x, y), 3);
        const double dz = std::abs(img.z(x, y) - ray_box(cam, pose, h, x, y));
        max_dz = std::max(max_dz, dz);
        ++depth_checked;
      } else {
        ASSERT_EQ(img.label(x, y), -1);
      }
    }
  std::printf("cube: %d pixels compared, %d boundary-exact skipped, max |dz| %.3g m\n", depth_checked, uncertain, max_dz);
  EXPECT_LT(max_dz, 1e-5);
  EXPECT_GT(depth_checked, 5000);
  EXPECT_LT(uncertain, 20);
  EXPECT_EQ(checked + uncertain, cam.width * cam.height);
}

TEST(CpuRasterizer, AxisAlignedCubeIsTheProjectedSquareAtPlaneDepth) {
  const Camera cam = lmo_camera();
  const Eigen::Isometry3f pose = make_pose(0, 0, 0, {0.013f, -0.021f, 0.8f});
  expect_cube_matches_analytic(cam, pose, 0.2f);
  // Only the front face (z = 0.7 m) is visible: the covered set is exactly the projected square.
  const Mesh cube = srp::test::make_cube(0.2f);
  const Image img = render(cam, {{&cube, pose, 3}});
  const double z = 0.7;
  const double u0 = cam.fx * (0.013 - 0.1) / z + cam.cx, u1 = cam.fx * (0.013 + 0.1) / z + cam.cx;
  const double v0 = cam.fy * (-0.021 - 0.1) / z + cam.cy, v1 = cam.fy * (-0.021 + 0.1) / z + cam.cy;
  int expected = 0, covered = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      expected += x > u0 && x < u1 && y > v0 && y < v1;
      covered += img.z(x, y) > 0;
      if (img.z(x, y) > 0) {
        ASSERT_NEAR(img.z(x, y), z, 1e-6);
      }
    }
  EXPECT_EQ(covered, expected);
}

TEST(CpuRasterizer, RotatedCubeMatchesRayBoxDepth) {
  const Camera cam = lmo_camera();
  expect_cube_matches_analytic(cam, make_pose(0.5f, -0.7f, 0.3f, {-0.04f, 0.03f, 0.9f}), 0.2f);
  expect_cube_matches_analytic(cam, make_pose(2.1f, 0.4f, -1.2f, {0.25f, -0.15f, 1.3f}), 0.15f);
}

TEST(CpuRasterizer, SphereDepthWithinTessellationError) {
  const Camera cam = lmo_camera();
  const float r = 0.1f;
  const int rings = 64, segments = 128;
  const Mesh sphere = srp::test::make_sphere(r, rings, segments);
  const Eigen::Vector3f centre(0.03f, -0.02f, 0.7f);
  const Image img = render(cam, {{&sphere, make_pose(0.3f, 0.2f, 0.1f, centre), 5}});
  // Faces are inscribed: they lie inside the sphere by at most the sagitta of a face.
  const double alpha = std::hypot(M_PI / rings, 2 * M_PI / segments) / 2;
  const double sag = r * (1 - std::cos(alpha));
  const Eigen::Vector3d c = centre.cast<double>();
  int checked = 0;
  double max_dz = 0, min_dz = 1;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const bool drawn = img.z(x, y) > 0;
      if (drawn) {
        ASSERT_GT(ray_sphere(cam, c, r * (1 + 1e-6), x, y), 0) << "outside the sphere: " << x << "," << y;
      }
      if (ray_sphere(cam, c, r * std::cos(alpha) * (1 - 1e-6), x, y) > 0) {
        ASSERT_TRUE(drawn) << "inside the inscribed mesh yet not drawn: " << x << "," << y;
      }
      const double za = ray_sphere(cam, c, r, x, y);
      if (!drawn || za <= 0) continue;
      const Eigen::Vector3d p = pixel_ray(cam, x, y) * za;
      const double cosang = (p - c).normalized().dot(-pixel_ray(cam, x, y).normalized());
      if (cosang < 0.5) continue;  // grazing: the along-ray error grows as 1/cos
      const double dz = img.z(x, y) - za;
      min_dz = std::min(min_dz, dz);
      max_dz = std::max(max_dz, dz);
      ++checked;
    }
  std::printf("sphere: %d pixels, dz in [%.3g, %.3g] m, sag bound %.3g m\n", checked, min_dz, max_dz, sag / 0.45);
  EXPECT_GT(checked, 12000);
  EXPECT_GT(min_dz, -2e-6);           // never in front of the true surface
  EXPECT_LT(max_dz, sag / 0.45 + 2e-6);  // never behind the faces' worst sag (cos 60 deg, less the face tilt)
  EXPECT_GT(max_dz, sag * 0.2);       // and the test sees the tessellation at all
}

TEST(CpuRasterizer, CompositesOverBackgroundNearerWins) {
  const Camera cam = lmo_camera();
  const Mesh cube = srp::test::make_cube(0.2f);
  const Eigen::Isometry3f pose = make_pose(0, 0, 0, {0.f, 0.f, 0.8f});  // front face at 0.7 m
  const Image plain = render(cam, {{&cube, pose, 1}});
  Image img(cam);
  // Background: left half nearer (0.6 m, label 7), right half farther (1.0 m, label 8), a band of
  // rows empty.
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const size_t i = size_t(y) * cam.width + x;
      if (y >= 200 && y < 220) continue;
      img.depth[i] = x < 320 ? 0.6f : 1.0f;
      img.labels[i] = x < 320 ? 7 : 8;
    }
  const RenderItem item{&cube, pose, 1};
  Rasterizer().rasterize(cam, &item, 1, img.depth.data(), img.labels.data());
  int kept_near = 0, replaced = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const bool cube_px = plain.z(x, y) > 0;
      const bool empty_bg = y >= 200 && y < 220;
      if (cube_px && (empty_bg || x >= 320)) {
        ASSERT_EQ(img.z(x, y), plain.z(x, y));
        ASSERT_EQ(img.label(x, y), 1);
        ++replaced;
      } else if (empty_bg) {
        ASSERT_EQ(img.z(x, y), 0.f);
        ASSERT_EQ(img.label(x, y), -1);
      } else {
        ASSERT_EQ(img.z(x, y), x < 320 ? 0.6f : 1.0f);
        ASSERT_EQ(img.label(x, y), x < 320 ? 7 : 8);
        kept_near += cube_px;
      }
    }
  EXPECT_GT(kept_near, 5000);
  EXPECT_GT(replaced, 5000);
}

TEST(CpuRasterizer, CullsBackFaces) {
  const Camera cam = lmo_camera();
  // One triangle at z = 1 m; seen from the camera its vertices run (u, v): (0,0) -> (1,0) -> (0,1)
  // in image coordinates, which is clockwise on screen: its normal points away (+z).
  Mesh away;
  away.vertices = {{-0.1f, -0.1f, 1.f}, {0.1f, -0.1f, 1.f}, {-0.1f, 0.1f, 1.f}};
  away.triangles = {{0, 1, 2}};
  const Image a = render(cam, {{&away, Eigen::Isometry3f::Identity(), 1}});
  for (float z : a.depth) ASSERT_EQ(z, 0.f);
  Mesh toward = away;
  toward.triangles = {{0, 2, 1}};
  const Image b = render(cam, {{&toward, Eigen::Isometry3f::Identity(), 1}});
  int covered = 0;
  for (float z : b.depth) covered += z > 0;
  // Area of the projected right triangle: (0.2 * fx) * (0.2 * fy) / 2 pixels.
  EXPECT_NEAR(covered, 0.2 * cam.fx * 0.2 * cam.fy / 2, 0.01 * 0.2 * cam.fx * 0.2 * cam.fy / 2);

  // The camera inside a closed cube sees only back faces (and clips the ones around it).
  const Mesh room = srp::test::make_cube(2.f);
  const Image inside = render(cam, {{&room, make_pose(0.2f, 0.1f, 0.f, {0.1f, 0.f, 0.2f}), 1}});
  for (float z : inside.depth) ASSERT_EQ(z, 0.f);
  for (int32_t l : inside.labels) ASSERT_EQ(l, -1);
}

// Renders one triangle (made to face the camera) and checks every pixel against the analytic ray-
// plane intersection: covered iff the hit lies inside the triangle and not nearer than the near
// plane, at the analytic depth. Returns the number of covered pixels.
int expect_triangle_matches_analytic(const Camera& cam, Eigen::Vector3f p0, Eigen::Vector3f p1, Eigen::Vector3f p2) {
  if (((p1 - p0).cross(p2 - p0)).dot(p0) > 0) std::swap(p1, p2);  // face the camera
  Mesh tri;
  tri.vertices = {p0, p1, p2};
  tri.triangles = {{0, 1, 2}};
  const Image img = render(cam, {{&tri, Eigen::Isometry3f::Identity(), 4}});
  const Eigen::Vector3d a = p0.cast<double>(), b = p1.cast<double>(), c = p2.cast<double>();
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double near = srp::DepthRenderer::near_plane;
  int covered = 0, uncertain = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const float d = img.z(x, y);
      EXPECT_TRUE(std::isfinite(d));
      const Eigen::Vector3d ray = pixel_ray(cam, x, y);
      const double z = n.dot(a) / n.dot(ray);  // ray parameter = depth
      const Eigen::Vector3d q = ray * z;
      // Normalised barycentrics of q.
      const double b0 = n.dot((c - b).cross(q - b)) / n.squaredNorm();
      const double b1 = n.dot((a - c).cross(q - c)) / n.squaredNorm();
      const double b2 = n.dot((b - a).cross(q - a)) / n.squaredNorm();
      const double m = std::min(b0, std::min(b1, b2));
      const bool in_strict = z >= near * (1 + 1e-6) && m > 1e-6;
      const bool in_loose = z >= near * (1 - 1e-6) && m > -1e-6;
      if (in_strict != in_loose) {
        ++uncertain;
        continue;
      }
      EXPECT_EQ(d > 0, in_strict) << x << "," << y << " z " << z;
      if (d > 0 && in_strict) {
        EXPECT_GE(d, near * (1 - 1e-6));
        EXPECT_NEAR(d, z, 2e-5 * z + 1e-7) << x << "," << y;
        EXPECT_EQ(img.label(x, y), 4);
        ++covered;
      }
      if (::testing::Test::HasFailure()) return covered;
    }
  EXPECT_LT(uncertain, 20);
  return covered;
}

TEST(CpuRasterizer, ClipsTrianglesCrossingTheNearPlane) {
  const Camera cam = lmo_camera();
  // A floor 0.1 m below the camera (y down) from behind the camera to 3 m ahead: clipped, and the
  // visible part fills the lower image.
  EXPECT_GT(expect_triangle_matches_analytic(cam, {-1.f, 0.1f, -0.5f}, {1.f, 0.1f, -0.5f}, {0.f, 0.1f, 3.f}), 30000);
  // A steep wall on the plane z = 0.005 + 2 x: it crosses z = near at u = cx + fx / 4 inside the
  // image, so the cut itself is visible (nothing drawn left of it).
  auto wall = [](float x, float y) { return Eigen::Vector3f(x, y, 0.005f + 2 * x); };
  EXPECT_GT(expect_triangle_matches_analytic(cam, wall(-0.002f, -0.1f), wall(0.1f, 0.f), wall(-0.002f, 0.1f)), 3000);
}

std::vector<RenderItem> two_object_scene(const Mesh& cube, const Mesh& sphere) {
  return {{&cube, make_pose(0.4f, -0.6f, 0.2f, {-0.05f, 0.02f, 0.85f}), 1},
          {&sphere, make_pose(0.1f, 0.2f, 0.3f, {0.06f, -0.03f, 0.8f}), 2}};
}

TEST(CpuRasterizer, RoiAtScaleOneIsBitIdenticalToTheFullRender) {
  const Camera cam = lmo_camera();
  const Mesh cube = srp::test::make_cube(0.15f), sphere = srp::test::make_sphere(0.06f, 24, 48);
  const auto items = two_object_scene(cube, sphere);
  const Image full = render(cam, items);
  for (const auto& box : {std::array<int, 4>{200, 150, 160, 120}, std::array<int, 4>{251, 163, 97, 101}}) {
    const Camera roi = cam.crop(box[0], box[1], box[2], box[3], box[2], box[3]);
    const Image part = render(roi, items);
    int covered = 0;
    for (int y = 0; y < roi.height; ++y)
      for (int x = 0; x < roi.width; ++x) {
        const float a = part.z(x, y), b = full.z(x + box[0], y + box[1]);
        ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << x << "," << y;
        ASSERT_EQ(part.label(x, y), full.label(x + box[0], y + box[1]));
        covered += a > 0;
      }
    EXPECT_GT(covered, 1000);
  }
}

TEST(CpuRasterizer, RoiAtAnotherScaleSamplesTheSameRays) {
  const Camera cam = lmo_camera();
  const Mesh cube = srp::test::make_cube(0.15f), sphere = srp::test::make_sphere(0.06f, 24, 48);
  const auto items = two_object_scene(cube, sphere);
  const Image full = render(cam, items);
  // Downsampling by 3: ROI pixel (i, j) has the ray of full pixel (x0 + 3i + 1, y0 + 3j + 1).
  const int x0 = 181, y0 = 120, w = 80, h = 70;
  const Camera roi = cam.crop(x0, y0, 3 * w, 3 * h, w, h);
  const Image part = render(roi, items);
  int mismatched = 0, covered = 0;
  double max_dz = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const int fx = x0 + 3 * i + 1, fy = y0 + 3 * j + 1;
      const float a = part.z(i, j), b = full.z(fx, fy);
      if ((a > 0) != (b > 0) || part.label(i, j) != full.label(fx, fy)) {
        ++mismatched;
        continue;
      }
      if (a > 0) {
        max_dz = std::max(max_dz, double(std::abs(a - b)));
        ++covered;
      }
    }
  EXPECT_LE(mismatched, 2);  // only a pixel centre within ~1e-5 px of an edge could differ
  EXPECT_LT(max_dz, 1e-5);
  EXPECT_GT(covered, 1000);
}

TEST(CpuRasterizer, ThreadCountDoesNotChangeTheBytes) {
  const Camera cam = lmo_camera();
  const Mesh cube = srp::test::make_cube(0.15f), sphere = srp::test::make_sphere(0.06f, 24, 48);
  const auto items = two_object_scene(cube, sphere);
  std::vector<Image> images;
  for (int threads : {1, 2, 3}) {
    srp::CpuRenderer r(threads);
    Image img(cam);
    r.render(cam, items.data(), items.size(), img.depth.data(), img.labels.data());
    images.push_back(std::move(img));
  }
  // And a hand-made split into uneven row bands.
  Image bands(cam);
  Rasterizer r;
  for (int y0 = 0; y0 < cam.height; y0 += 37)
    r.rasterize(cam, items.data(), items.size(), bands.depth.data(), bands.labels.data(), y0,
                std::min(cam.height, y0 + 37));
  images.push_back(std::move(bands));
  int covered = 0;
  for (float z : images[0].depth) covered += z > 0;
  EXPECT_GT(covered, 10000);
  for (size_t k = 1; k < images.size(); ++k) {
    EXPECT_EQ(std::memcmp(images[0].depth.data(), images[k].depth.data(), images[0].depth.size() * 4), 0) << k;
    EXPECT_EQ(images[0].labels, images[k].labels) << k;
  }
}

// Small renders stay on the calling thread (CpuRenderer does not wake its pool for them), large ones
// are split into bands: both must give the single-threaded bytes.
TEST(CpuRasterizer, SmallAndLargeViewsGiveTheSameBytesOnAnyThreadCount) {
  const Camera full = lmo_camera();
  const Mesh cube = srp::test::make_cube(0.15f), sphere = srp::test::make_sphere(0.06f, 24, 48);
  const auto items = two_object_scene(cube, sphere);
  srp::CpuRenderer one(1), two(2);
  for (const Camera& cam : {full, full.crop(0, 0, 640, 480, 160, 120), full.crop(230, 150, 180, 180, 100, 100)}) {
    const Image ref = render(cam, items);
    Image a(cam), b(cam);
    one.render(cam, items.data(), items.size(), a.depth.data(), a.labels.data());
    two.render(cam, items.data(), items.size(), b.depth.data(), b.labels.data());
    int covered = 0;
    for (float z : ref.depth) covered += z > 0;
    EXPECT_GT(covered, cam.width * cam.height / 20) << cam.width;
    EXPECT_EQ(std::memcmp(ref.depth.data(), a.depth.data(), ref.depth.size() * 4), 0) << cam.width;
    EXPECT_EQ(std::memcmp(ref.depth.data(), b.depth.data(), ref.depth.size() * 4), 0) << cam.width;
    EXPECT_EQ(ref.labels, a.labels) << cam.width;
    EXPECT_EQ(ref.labels, b.labels) << cam.width;
  }
}

// Tiny triangles, slivers and far-reaching thin triangles with vertices on a 2^-10 px grid (exact in
// float and double: fx = 512, z = 1, |u|, |v| < 2^14), against the coverage rule evaluated exactly
// here. This exercises the float culling pass at its limits: vertices on pixel centres (box bounds),
// edge-on and nearly edge-on triangles whose float area has the wrong sign (the facing tolerance),
// coordinates far outside the image.
TEST(CpuRasterizer, TinyAndSliverTrianglesOnADyadicGridMatchExactCoverage) {
  Camera cam;
  cam.fx = cam.fy = 512;
  cam.cx = 64;
  cam.cy = 48;
  cam.width = 128;
  cam.height = 96;
  std::mt19937 rng(12345);
  constexpr double g = 1.0 / 1024;  // the grid
  const auto units = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  struct Tri {
    double u[3], v[3];
  };
  std::vector<Tri> tris;
  for (int i = 0; i < 8000; ++i) {
    Tri t;
    // Vertex 0 on a pixel centre, an eighth or a 2^-10 fraction away from one.
    const int snap = i % 3 == 0 ? 1024 : i % 3 == 1 ? 128 : 1;
    t.u[0] = units(-4, 132) + units(-8, 8) * snap % 1024 * g;
    t.v[0] = units(-4, 100) + units(-8, 8) * snap % 1024 * g;
    const int kind = i % 4;
    if (kind == 0) {  // tiny: up to 3 px
      for (int k = 1; k < 3; ++k) {
        t.u[k] = t.u[0] + units(-3072, 3072) * g;
        t.v[k] = t.v[0] + units(-3072, 3072) * g;
      }
    } else if (kind != 3) {  // slivers: vertex 2 on or a few grid steps off the line through 0 and 1
      const int reach = kind == 1 ? 4 : 400;  // px
      const int du = 8 * units(-128 * reach, 128 * reach), dv = 8 * units(-128 * reach, 128 * reach);
      const int j = units(1, 7);
      t.u[1] = t.u[0] + du * g;
      t.v[1] = t.v[0] + dv * g;
      t.u[2] = t.u[0] + (du / 8 * j + units(-2, 2)) * g;
      t.v[2] = t.v[0] + (dv / 8 * j + units(-2, 2)) * g;
    } else {  // up to 16 000 px long, 2^-9 px wide, around a pixel centre: float areas of such
              // triangles have the wrong sign about once in a hundred
      const int cu = units(0, 127), cv = units(0, 95), du = units(-8000, 8000), dv = units(-8000, 8000);
      const double s[3] = {-1.0, 1.0, units(-7, 7) / 8.0}, e[3] = {g, g, -g};  // c between the sides
      for (int k = 0; k < 3; ++k) {
        t.u[k] = cu + s[k] * du + e[k];
        t.v[k] = cv + s[k] * dv + e[k];
      }
    }
    tris.push_back(t);
  }
  Mesh mesh;
  for (const Tri& t : tris) {
    const uint32_t base = uint32_t(mesh.vertices.size());
    for (int k = 0; k < 3; ++k)
      mesh.vertices.emplace_back(float((t.u[k] - cam.cx) / 512), float((t.v[k] - cam.cy) / 512), 0.f);
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
  const Image img = render(cam, {{&mesh, make_pose(0, 0, 0, {0.f, 0.f, 1.f}), 1}});
  // The reference: front faces have negative area in (u, v); inside = every edge function of the
  // positive-area order (0, 2, 1) positive, or zero on a top or left edge. All values are exact.
  std::vector<uint8_t> want(size_t(cam.width) * cam.height, 0);
  int fronts = 0;
  for (const Tri& t : tris) {
    const double area = (t.u[1] - t.u[0]) * (t.v[2] - t.v[0]) - (t.v[1] - t.v[0]) * (t.u[2] - t.u[0]);
    if (!(area < 0)) continue;
    ++fronts;
    const int o[3] = {0, 2, 1};
    const auto lo = [](const double* c, int limit) {
      return std::max(0, std::min(limit, int(std::ceil(std::min({c[0], c[1], c[2]})))));
    };
    const auto hi = [](const double* c, int limit) {
      return std::max(-1, std::min(limit - 1, int(std::floor(std::max({c[0], c[1], c[2]})))));
    };
    for (int y = lo(t.v, cam.height); y <= hi(t.v, cam.height); ++y)
      for (int x = lo(t.u, cam.width); x <= hi(t.u, cam.width); ++x) {
        bool inside = true;
        for (int e = 0; e < 3 && inside; ++e) {
          const int i = o[(e + 1) % 3], j = o[(e + 2) % 3];
          const double du = t.u[j] - t.u[i], dv = t.v[j] - t.v[i];
          const double w = du * (y - t.v[i]) - dv * (x - t.u[i]);
          const bool top_left = dv < 0 || (dv == 0 && du > 0);
          inside = top_left ? w >= 0 : w > 0;
        }
        if (inside) want[size_t(y) * cam.width + x] = 1;
      }
  }
  int covered = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const bool drawn = img.z(x, y) > 0;
      ASSERT_EQ(drawn, want[size_t(y) * cam.width + x] != 0) << "pixel " << x << "," << y;
      if (drawn) ASSERT_EQ(img.z(x, y), 1.f);
      covered += drawn;
    }
  std::printf("dyadic: %d front faces, %d pixels covered\n", fronts, covered);
  EXPECT_GT(fronts, 2000);
  EXPECT_GT(covered, 800);
}

TEST(CpuRasterizer, ZeroItemsAndEmptyMeshesLeaveBuffersUntouched) {
  const Camera cam = lmo_camera();
  Image img(cam);
  for (size_t i = 0; i < img.depth.size(); ++i) {
    img.depth[i] = float(i % 7) * 0.25f;
    img.labels[i] = int32_t(i % 5);
  }
  const Image before = img;
  Rasterizer r;
  r.rasterize(cam, nullptr, 0, img.depth.data(), img.labels.data());
  const Mesh empty;
  const RenderItem item{&empty, Eigen::Isometry3f::Identity(), 9};
  r.rasterize(cam, &item, 1, img.depth.data(), img.labels.data());
  srp::CpuRenderer(2).render(cam, nullptr, 0, img.depth.data(), img.labels.data());
  EXPECT_EQ(img.depth, before.depth);
  EXPECT_EQ(img.labels, before.labels);
}

TEST(CpuRasterizer, RejectsBadArguments) {
  const Camera cam = lmo_camera();
  Image img(cam);
  Rasterizer r;
  const RenderItem null_mesh{nullptr, Eigen::Isometry3f::Identity(), 1};
  try {
    r.rasterize(cam, &null_mesh, 1, img.depth.data(), img.labels.data());
    FAIL() << "no error for a null mesh";
  } catch (const srp::Error& e) {
    EXPECT_EQ(e.code(), SRP_E_INVALID_ARG);
    EXPECT_NE(std::string(e.what()).find("items[0].mesh"), std::string::npos) << e.what();
  }
  const Mesh cube = srp::test::make_cube(0.1f);
  const RenderItem item{&cube, make_pose(0, 0, 0, {0, 0, 1}), 1};
  EXPECT_THROW(r.rasterize(cam, &item, 1, img.depth.data(), img.labels.data(), 10, 481), srp::Error);
  EXPECT_THROW(r.rasterize(cam, &item, 1, nullptr, img.labels.data()), srp::Error);
  Camera bad = cam;
  bad.fx = 0;
  EXPECT_THROW(r.rasterize(bad, &item, 1, img.depth.data(), img.labels.data()), srp::Error);
  // Labels are optional: depth-only rendering.
  r.rasterize(cam, &item, 1, img.depth.data(), nullptr);
  int covered = 0;
  for (float z : img.depth) covered += z > 0;
  EXPECT_GT(covered, 1000);
}

// A plane tessellated so that every vertex and every diagonal falls exactly on pixel centres: the
// top-left rule and the shared-edge evaluation must leave no crack.
TEST(CpuRasterizer, SharedEdgesThroughPixelCentresLeaveNoCracks) {
  Camera cam;
  cam.fx = cam.fy = 512;  // with x = k / 64 at z = 1: u = 8 k + cx, exact in float
  cam.cx = 96;
  cam.cy = 64;
  cam.width = 192;
  cam.height = 128;
  Mesh grid;
  const int n = 40;  // vertices per side, spacing 8 px, covering [-160, 152] px around the centre
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) grid.vertices.emplace_back(float(i - 20) / 64.f, float(j - 20) / 64.f, 0.f);
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const uint32_t a = uint32_t(j * n + i), b = a + 1, c = a + uint32_t(n), d = c + 1;
      // Normals towards the camera (-z).
      grid.triangles.push_back({a, c, b});
      grid.triangles.push_back({b, c, d});
    }
  const Image img = render(cam, {{&grid, make_pose(0, 0, 0, {0.f, 0.f, 1.f}), 1}});
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) ASSERT_EQ(img.z(x, y), 1.f) << "crack at " << x << "," << y;
  // A second pose with a generic rotation: interior pixels are all covered too.
  const Eigen::Isometry3f tilt = make_pose(0.3f, -0.2f, 0.05f, {0.f, 0.f, 1.f});
  const Image t = render(cam, {{&grid, tilt, 1}});
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) ASSERT_GT(t.z(x, y), 0.f) << "crack at " << x << "," << y;
}

}  // namespace
