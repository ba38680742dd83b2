// The OSMesa reference renderer against analytic geometry: ray/box depth, labels, compositing,
// culling, near-plane clipping, crops, determinism, threads and argument errors.
#include "render/osmesa_renderer.hpp"

#include "core/error.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

namespace {

using srp::Camera;
using srp::Mesh;
using srp::RenderItem;

Camera vga() {
  Camera c;
  c.fx = 525;
  c.fy = 530;
  c.cx = 319.5;
  c.cy = 239.5;
  c.width = 640;
  c.height = 480;
  return c;
}

Eigen::Isometry3f pose(const Eigen::Vector3f& t, const Eigen::Vector3f& axis, float angle) {
  Eigen::Isometry3f p = Eigen::Isometry3f::Identity();
  p.linear() = Eigen::AngleAxisf(angle, axis.normalized()).toRotationMatrix();
  p.translation() = t;
  return p;
}

// Analytic z of the nearest hit of pixel (u, v)'s ray with a box of half-size `half` at `pose`
// (slab method in the box frame), 0 when it misses or the hit is nearer than the near plane.
double ray_box_z(const Camera& cam, double u, double v, const Eigen::Isometry3f& pose, double half) {
  const Eigen::Vector3d d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);  // z component 1: t = z
  const Eigen::Matrix3d rt = pose.linear().cast<double>().transpose();
  const Eigen::Vector3d o = rt * (-pose.translation().cast<double>());
  const Eigen::Vector3d dl = rt * d;
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(dl[k]) < 1e-15) {
      if (std::abs(o[k]) > half) return 0;
      continue;
    }
    double a = (-half - o[k]) / dl[k], b = (half - o[k]) / dl[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 > t1 || t0 < srp::DepthRenderer::near_plane) return 0;
  return t0;
}

struct Box {
  Eigen::Isometry3f pose;
  float side;
  int32_t label;
};

// The analytic nearest-box image.
void analytic(const Camera& cam, const std::vector<Box>& boxes, std::vector<double>& z, std::vector<int32_t>& label) {
  z.assign(size_t(cam.width) * cam.height, 0.0);
  label.assign(z.size(), -1);
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const size_t p = size_t(v) * cam.width + u;
      for (const Box& b : boxes) {
        const double d = ray_box_z(cam, u, v, b.pose, b.side / 2);
        if (d > 0 && (z[p] == 0 || d < z[p])) {
          z[p] = d;
          label[p] = b.label;
        }
      }
    }
}

// A pixel whose 4-neighbourhood is not uniformly covered (or uniformly labelled) in `lab`.
bool on_edge(const std::vector<int32_t>& lab, int w, int h, int u, int v) {
  const int32_t c = lab[size_t(v) * w + u];
  const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int x = u + du[k], y = v + dv[k];
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    if (lab[size_t(y) * w + x] != c) return true;
  }
  return false;
}

struct Compare {
  size_t interior_mismatch = 0;  // coverage or label differs away from analytic edges
  size_t edge_mismatch = 0;
  size_t both = 0;
  double max_dz = 0;
};

Compare compare(const Camera& cam, const std::vector<double>& az, const std::vector<int32_t>& al,
                const std::vector<float>& z, const std::vector<int32_t>& l) {
  Compare c;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const size_t p = size_t(v) * cam.width + u;
      const bool ac = az[p] > 0, rc = z[p] > 0;
      if (ac != rc || (ac && al[p] != l[p])) {
        (on_edge(al, cam.width, cam.height, u, v) ? c.edge_mismatch : c.interior_mismatch)++;
        continue;
      }
      if (ac) {
        ++c.both;
        c.max_dz = std::max(c.max_dz, std::abs(double(z[p]) - az[p]));
      }
    }
  return c;
}

std::vector<RenderItem> items_of(const std::vector<Box>& boxes, std::vector<Mesh>& meshes) {
  meshes.clear();
  for (const Box& b : boxes) meshes.push_back(srp::test::make_cube(b.side));
  std::vector<RenderItem> items;
  for (size_t i = 0; i < boxes.size(); ++i) items.push_back({&meshes[i], boxes[i].pose, boxes[i].label});
  return items;
}

TEST(OsmesaRenderer, AxisAlignedCubeFaceIsExactPlane) {
  srp::OsmesaRenderer r;
  const Camera cam = vga();
  const Mesh cube = srp::test::make_cube(0.2f);
  const RenderItem item{&cube, pose({0.03f, -0.02f, 0.8f}, {0, 0, 1}, 0), 5};
  std::vector<float> z(size_t(cam.width) * cam.height, 0.f);
  std::vector<int32_t> l(z.size(), -1);
  r.render(cam, &item, 1, z.data(), l.data());
  // Front face at z = 0.7 spans x in [-0.07, 0.13], y in [-0.12, 0.08]: u = 525 x / 0.7 + 319.5.
  size_t covered = 0;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const size_t p = size_t(v) * cam.width + u;
      const double x = (u - cam.cx) / cam.fx * 0.7, y = (v - cam.cy) / cam.fy * 0.7;
      const bool inside = x > -0.07 && x < 0.13 && y > -0.12 && y < 0.08;
      const bool clear = std::abs(x + 0.07) > 0.002 && std::abs(x - 0.13) > 0.002 &&
                         std::abs(y + 0.12) > 0.002 && std::abs(y - 0.08) > 0.002;
      if (z[p] > 0) ++covered;
      if (!clear) continue;
      ASSERT_EQ(z[p] > 0, inside) << "pixel " << u << "," << v;
      if (inside) {
        ASSERT_NEAR(z[p], 0.7, 1e-5) << "pixel " << u << "," << v;
        ASSERT_EQ(l[p], 5);
      } else {
        ASSERT_EQ(l[p], -1);
      }
    }
  // 0.2 m at 0.7 m: 150 x 151.4 pixels.
  EXPECT_NEAR(double(covered), 150.0 * 151.43, 400.0);
}

TEST(OsmesaRenderer, RotatedCubeMatchesRayCast) {
  srp::OsmesaRenderer r;
  const Camera cam = vga();
  const std::vector<Box> boxes = {{pose({0.02f, 0.01f, 0.9f}, {1, 2, 0.5f}, 0.7f), 0.25f, 1}};
  std::vector<Mesh> meshes;
  const auto items = items_of(boxes, meshes);
  std::vector<float> z(size_t(cam.width) * cam.height, 0.f);
  std::vector<int32_t> l(z.size(), -1);
  r.render(cam, items.data(), items.size(), z.data(), l.data());
  std::vector<double> az;
  std::vector<int32_t> al;
  analytic(cam, boxes, az, al);
  const Compare c = compare(cam, az, al, z, l);
  RecordProperty("max_dz_m", std::to_string(c.max_dz));
  RecordProperty("edge_mismatch", std::to_string(c.edge_mismatch));
  EXPECT_GT(c.both, 20000u);
  EXPECT_EQ(c.interior_mismatch, 0u);
  EXPECT_LT(c.edge_mismatch, 40u);  // of a ~700 pixel silhouette
  EXPECT_LT(c.max_dz, 1e-4);
}

TEST(OsmesaRenderer, LabelsFollowTheNearestSurface) {
  srp::OsmesaRenderer r;
  const Camera cam = vga();
  // A small cube in front of a large one, partly occluding it, and a third one off to the side.
  const std::vector<Box> boxes = {{pose({0.0f, 0.0f, 1.0f}, {0, 1, 1}, 0.4f), 0.3f, 7},
                                  {pose({-0.08f, 0.03f, 0.7f}, {1, 0, 1}, 0.9f), 0.1f, 3},
                                  {pose({0.35f, -0.1f, 1.2f}, {1, 1, 1}, 0.3f), 0.15f, 11}};
  std::vector<Mesh> meshes;
  const auto items = items_of(boxes, meshes);
  std::vector<float> z(size_t(cam.width) * cam.height, 0.f);
  std::vector<int32_t> l(z.size(), -1);
  r.render(cam, items.data(), items.size(), z.data(), l.data());
  std::vector<double> az;
  std::vector<int32_t> al;
  analytic(cam, boxes, az, al);
  const Compare c = compare(cam, az, al, z, l);
  EXPECT_EQ(c.interior_mismatch, 0u);
  EXPECT_LT(c.edge_mismatch, 120u);
  EXPECT_LT(c.max_dz, 1e-4);
  size_t n3 = 0, n7 = 0, n11 = 0;
  for (int32_t x : l) n3 += x == 3, n7 += x == 7, n11 += x == 11;
  EXPECT_GT(n3, 1000u);
  EXPECT_GT(n7, 10000u);
  EXPECT_GT(n11, 1000u);
}

TEST(OsmesaRenderer, CompositesOverBackground) {
  srp::OsmesaRenderer r;
  const Camera cam = vga();
  const std::vector<Box> boxes = {{pose({0.0f, 0.0f, 0.7f}, {0, 1, 0}, 0.3f), 0.3f, 4}};
  std::vector<Mesh> meshes;
  const auto items = items_of(boxes, meshes);
  // Background: empty in the top rows, nearer than the cube on the left, farther on the right.
  std::vector<float> bg(size_t(cam.width) * cam.height);
  std::vector<int32_t> bl(bg.size());
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const size_t p = size_t(v) * cam.width + u;
      bg[p] = v < 200 ? 0.f : (u < 300 ? 0.5f : 1.5f);
      bl[p] = v < 200 ? -1 : 9;
    }
  std::vector<float> z = bg;
  std::vector<int32_t> l = bl;
  r.render(cam, items.data(), items.size(), z.data(), l.data());
  std::vector<double> az;
  std::vector<int32_t> al;
  analytic(cam, boxes, az, al);
  std::vector<double> ez(bg.size());
  std::vector<int32_t> el(bg.size());
  for (size_t p = 0; p < bg.size(); ++p) {
    const bool cube_wins = az[p] > 0 && (bg[p] == 0 || az[p] < bg[p]);
    ez[p] = cube_wins ? az[p] : bg[p];
    el[p] = cube_wins ? al[p] : bl[p];
  }
  const Compare c = compare(cam, ez, el, z, l);
  EXPECT_EQ(c.interior_mismatch, 0u);
  EXPECT_LT(c.max_dz, 1e-4);
  // Where the background is nearer it is untouched, bit for bit.
  size_t kept = 0;
  for (int v = 210; v < cam.height; ++v)
    for (int u = 0; u < 290; ++u) {
      const size_t p = size_t(v) * cam.width + u;
      ASSERT_EQ(z[p], 0.5f);
      ASSERT_EQ(l[p], 9);
      ++kept;
    }
  EXPECT_GT(kept, 0u);
  // The cube does show over the far background and the empty rows.
  EXPECT_EQ(l[size_t(240) * cam.width + 400], 4);
  EXPECT_EQ(l[size_t(150) * cam.width + 320], 4);
}

TEST(OsmesaRenderer, EmptySceneLeavesBuffersUntouched) {
  srp::OsmesaRenderer r;
  const Camera cam = vga();
  std::vector<float> z(size_t(cam.width) * cam.height);
  std::vector<int32_t> l(z.size());
  for (size_t p = 0; p < z.size(); ++p) {
    z[p] = (p % 7 == 0) ? 0.f : 0.3f + 0.001f * float(p % 100);
    l[p] = int32_t(p % 13) - 1;
  }
  const auto z0 = z;
  const auto l0 = l;
  r.render(cam, nullptr, 0, z.data(), l.data());
  EXPECT_EQ(z, z0);
  EXPECT_EQ(l, l0);
  const Mesh empty;
  const Mesh cube = srp::test::make_cube(0.2f);
  const RenderItem e{&empty, Eigen::Isometry3f::Identity(), 3};
  r.render(cam, &e, 1, z.data(), l.data());
  EXPECT_EQ(z, z0);
  EXPECT_EQ(l, l0);
  // Behind the camera, and around the camera (every face is a back face from inside).
  const RenderItem behind{&cube, pose({0, 0, -1}, {0, 0, 1}, 0), 3};
  const RenderItem around{&cube, pose({0.01f, 0, 0.02f}, {1, 1, 0}, 0.2f), 3};
  r.render(cam, &behind, 1, z.data(), l.data());
  r.render(cam, &around, 1, z.data(), l.data());
  EXPECT_EQ(z, z0);
  EXPECT_EQ(l, l0);
}

TEST(OsmesaRenderer, CullsBackFaces) {
  srp::OsmesaRenderer r;
  const Camera cam = vga();
  // A triangle whose outward normal (counter-clockwise order) faces the camera, and its reverse.
  Mesh front;
  front.vertices = {{-0.1f, -0.1f, 0.5f}, {-0.1f, 0.1f, 0.5f}, {0.1f, 0.0f, 0.5f}};
  front.triangles = {{0, 1, 2}};
  {
    const auto& t = front.triangles[0];
    const auto& p = front.vertices;
    const Eigen::Vector3f n = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
    ASSERT_LT(n.z(), 0.f);  // the counter-clockwise normal points at the camera
  }
  Mesh back = front;
  back.triangles = {{0, 2, 1}};
  std::vector<float> z(size_t(cam.width) * cam.height, 0.f);
  std::vector<int32_t> l(z.size(), -1);
  const RenderItem fi{&front, Eigen::Isometry3f::Identity(), 1};
  r.render(cam, &fi, 1, z.data(), l.data());
  const size_t centre = size_t(240) * cam.width + 300;
  EXPECT_NEAR(z[centre], 0.5f, 1e-6);
  EXPECT_EQ(l[centre], 1);
  std::fill(z.begin(), z.end(), 0.f);
  const RenderItem bi{&back, Eigen::Isometry3f::Identity(), 1};
  r.render(cam, &bi, 1, z.data(), l.data());
  EXPECT_EQ(std::count(z.begin(), z.end(), 0.f), std::ptrdiff_t(z.size()));
}

TEST(OsmesaRenderer, ClipsAtNearPlane) {
  srp::OsmesaRenderer r;
  const Camera cam = vga();
  // The plane z = 0.05 - 10 y, facing the camera, crossing the near plane (0.01 m) at y = 0.004:
  // the ray of pixel row v (b = (v - cy) / fy) meets it at z = 0.05 / (1 + 10 b).
  Mesh plane;
  plane.vertices = {{-1, -0.1f, 1.05f}, {1, -0.1f, 1.05f}, {1, 0.1f, -0.95f}, {-1, 0.1f, -0.95f}};
  plane.triangles = {{0, 2, 1}, {0, 3, 2}};
  std::vector<float> z(size_t(cam.width) * cam.height, 0.f);
  std::vector<int32_t> l(z.size(), -1);
  const RenderItem item{&plane, Eigen::Isometry3f::Identity(), 2};
  r.render(cam, &item, 1, z.data(), l.data());
  size_t checked_in = 0, checked_out = 0;
  for (int v = 0; v < cam.height; ++v) {
    const double b = (v - cam.cy) / cam.fy;
    const double den = 1 + 10 * b;
    const double az = den > 0 ? 0.05 / den : 1e9;
    for (int u = 0; u < cam.width; u += 7) {
      const size_t p = size_t(v) * cam.width + u;
      if (az < 0.0095) {
        ASSERT_EQ(z[p], 0.f) << "row " << v << " is nearer than the near plane";
        ++checked_out;
      } else if (az > 0.0105 && az < 0.3) {
        ASSERT_NEAR(z[p], az, 2e-4) << "row " << v;
        ++checked_in;
      }
    }
  }
  EXPECT_GT(checked_in, 1000u);
  EXPECT_GT(checked_out, 100u);
}

TEST(OsmesaRenderer, CropMatchesFullImage) {
  srp::OsmesaRenderer r;
  const Camera cam = vga();
  const std::vector<Box> boxes = {{pose({0.05f, 0.02f, 0.8f}, {1, 2, 3}, 0.5f), 0.2f, 6}};
  std::vector<Mesh> meshes;
  const auto items = items_of(boxes, meshes);
  // A 2x upsampled crop of [280, 380) x [200, 300) against the analytic image of the crop camera.
  const Camera crop = cam.crop(280, 200, 100, 100, 200, 200);
  std::vector<float> z(size_t(crop.width) * crop.height, 0.f);
  std::vector<int32_t> l(z.size(), -1);
  r.render(crop, items.data(), items.size(), z.data(), l.data());
  std::vector<double> az;
  std::vector<int32_t> al;
  analytic(crop, boxes, az, al);
  const Compare c = compare(crop, az, al, z, l);
  EXPECT_EQ(c.interior_mismatch, 0u);
  EXPECT_LT(c.max_dz, 1e-4);
  EXPECT_GT(c.both, 10000u);
  // Same-scale crop: pixel (u, v) of the crop is pixel (u + 280, v + 200) of the full image.
  const Camera same = cam.crop(280, 200, 100, 100, 100, 100);
  std::vector<float> zf(size_t(cam.width) * cam.height, 0.f), zc(size_t(100) * 100, 0.f);
  std::vector<int32_t> lf(zf.size(), -1), lc(zc.size(), -1);
  r.render(cam, items.data(), items.size(), zf.data(), lf.data());
  r.render(same, items.data(), items.size(), zc.data(), lc.data());
  size_t differ = 0;
  for (int v = 0; v < 100; ++v)
    for (int u = 0; u < 100; ++u) {
      const float a = zf[size_t(v + 200) * cam.width + u + 280], b = zc[size_t(v) * 100 + u];
      if ((a > 0) != (b > 0)) ++differ;
      else if (a > 0) ASSERT_NEAR(a, b, 1e-5);
    }
  EXPECT_LT(differ, 5u);
}

TEST(OsmesaRenderer, DeterministicAndReuploadsChangedMesh) {
  srp::OsmesaRenderer r;
  const Camera cam = vga();
  Mesh cube = srp::test::make_cube(0.2f);
  const RenderItem item{&cube, pose({0, 0, 0.8f}, {1, 1, 0}, 0.3f), 1};
  std::vector<float> z1(size_t(cam.width) * cam.height, 0.f), z2 = z1;
  std::vector<int32_t> l1(z1.size(), -1), l2 = l1;
  r.render(cam, &item, 1, z1.data(), l1.data());
  r.render(cam, &item, 1, z2.data(), l2.data());
  EXPECT_EQ(z1, z2);
  EXPECT_EQ(l1, l2);
  // The same Mesh object with new contents (a small mesh is fingerprinted completely).
  for (auto& v : cube.vertices) v *= 0.5f;
  std::vector<float> z3(z1.size(), 0.f);
  std::vector<int32_t> l3(z1.size(), -1);
  r.render(cam, &item, 1, z3.data(), l3.data());
  const auto count = [](const std::vector<float>& z) { return std::count_if(z.begin(), z.end(), [](float d) { return d > 0; }); };
  EXPECT_NEAR(double(count(z3)) / double(count(z1)), 0.25, 0.03);
}

TEST(OsmesaRenderer, ConcurrentRenderersAgree) {
  const Camera cam = vga();
  const std::vector<Box> boxes = {{pose({0.0f, 0.0f, 0.9f}, {1, 2, 0.5f}, 0.7f), 0.25f, 1},
                                  {pose({0.1f, 0.05f, 0.7f}, {0, 1, 0}, 0.2f), 0.1f, 2}};
  std::vector<Mesh> meshes;
  const auto items = items_of(boxes, meshes);
  std::vector<float> ref(size_t(cam.width) * cam.height, 0.f);
  std::vector<int32_t> refl(ref.size(), -1);
  {
    srp::OsmesaRenderer r;
    r.render(cam, items.data(), items.size(), ref.data(), refl.data());
  }
  std::vector<int> bad(2, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      srp::OsmesaRenderer r;
      std::vector<float> z(ref.size());
      std::vector<int32_t> l(ref.size());
      for (int k = 0; k < 10; ++k) {
        std::fill(z.begin(), z.end(), 0.f);
        std::fill(l.begin(), l.end(), -1);
        r.render(cam, items.data(), items.size(), z.data(), l.data());
        if (z != ref || l != refl) ++bad[t];
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(bad[0], 0);
  EXPECT_EQ(bad[1], 0);
}

TEST(OsmesaRenderer, RejectsBadArguments) {
  srp::OsmesaRenderer r;
  Camera cam = vga();
  std::vector<float> z(size_t(cam.width) * cam.height, 0.f);
  std::vector<int32_t> l(z.size(), -1);
  const Mesh cube = srp::test::make_cube(0.2f);
  RenderItem item{&cube, pose({0, 0, 1}, {0, 0, 1}, 0), 1};
  auto code_of = [&](const Camera& c, const RenderItem* it, size_t n) {
    try {
      r.render(c, it, n, z.data(), l.data());
    } catch (const srp::Error& e) {
      return int(e.code());
    }
    return 0;
  };
  Camera bad = cam;
  bad.fx = 0;
  EXPECT_EQ(code_of(bad, &item, 1), SRP_E_INVALID_ARG);
  bad = cam;
  bad.width = 0;
  EXPECT_EQ(code_of(bad, &item, 1), SRP_E_INVALID_ARG);
  EXPECT_EQ(code_of(cam, nullptr, 1), SRP_E_INVALID_ARG);
  RenderItem null_mesh{nullptr, Eigen::Isometry3f::Identity(), 1};
  EXPECT_EQ(code_of(cam, &null_mesh, 1), SRP_E_INVALID_ARG);
  Mesh broken = cube;
  broken.triangles[3][1] = 99;
  RenderItem bi{&broken, item.camera_from_object, 1};
  EXPECT_EQ(code_of(cam, &bi, 1), SRP_E_INVALID_ARG);
  RenderItem nan_pose = item;
  nan_pose.camera_from_object.translation().x() = std::nanf("");
  EXPECT_EQ(code_of(cam, &nan_pose, 1), SRP_E_INVALID_ARG);
  EXPECT_EQ(code_of(cam, &item, 1), 0);  // the renderer still works after the errors
  EXPECT_GT(std::count_if(z.begin(), z.end(), [](float d) { return d > 0; }), 1000);
}

}  // namespace
