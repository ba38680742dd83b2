// Acceptance test of the two render backends: on the same multi-object scenes the CPU rasterizer and
// the OSMesa reference must cover the same pixels except on silhouette edges, agree on depth to
// 1 mm and on labels on >= 99.5 % of the pixels both cover — at 640x480 and at ROI crops.
#include "render/renderer.hpp"

#include "model/mesh.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace {

using srp::Camera;
using srp::Mesh;
using srp::RenderItem;

Camera vga() {
  Camera c;
  c.fx = 572.4;  // LM-O's intrinsics
  c.fy = 573.6;
  c.cx = 325.3;
  c.cy = 242.0;
  c.width = 640;
  c.height = 480;
  return c;
}

// A small portable generator, so the scenes are the same on every standard library.
struct Lcg {
  uint64_t s;
  explicit Lcg(uint64_t seed) : s(seed * 2862933555777941757ull + 3037000493ull) {}
  double uniform(double lo, double hi) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * double(s >> 11) * 0x1p-53;
  }
};

Eigen::Isometry3f random_pose(Lcg& rng, double z_lo, double z_hi, double spread) {
  Eigen::Vector3f axis(float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)));
  if (axis.norm() < 1e-3f) axis = Eigen::Vector3f::UnitZ();
  Eigen::Isometry3f p = Eigen::Isometry3f::Identity();
  p.linear() = Eigen::AngleAxisf(float(rng.uniform(0, 3.14159)), axis.normalized()).toRotationMatrix();
  const double z = rng.uniform(z_lo, z_hi);
  p.translation() = Eigen::Vector3f(float(rng.uniform(-spread, spread) * z), float(rng.uniform(-spread, spread) * z * 0.75),
                                    float(z));
  return p;
}

struct Stats {
  size_t both = 0, cpu_only = 0, gl_only = 0;
  size_t coverage_mismatch_off_edge = 0;  // must be 0
  size_t depth_ok = 0, label_ok = 0;
  double max_dz = 0;
  double mean_signed_dz = 0;  // cpu - osmesa over both-covered pixels
  double depth_fraction() const { return both ? double(depth_ok) / double(both) : 1.0; }
  double label_fraction() const { return both ? double(label_ok) / double(both) : 1.0; }
};

bool edge(const std::vector<float>& z, int w, int h, int u, int v) {
  const bool c = z[size_t(v) * w + u] > 0;
  const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int x = u + du[k], y = v + dv[k];
    if (x < 0 || y < 0 || x >= w || y >= h) continue;
    if ((z[size_t(y) * w + x] > 0) != c) return true;
  }
  return false;
}

Stats compare(const Camera& cam, const std::vector<float>& zc, const std::vector<int32_t>& lc,
              const std::vector<float>& zg, const std::vector<int32_t>& lg) {
  Stats s;
  double sum = 0;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const size_t p = size_t(v) * cam.width + u;
      const bool a = zc[p] > 0, b = zg[p] > 0;
      if (a != b) {
        (a ? s.cpu_only : s.gl_only)++;
        if (!edge(zc, cam.width, cam.height, u, v) && !edge(zg, cam.width, cam.height, u, v)) {
          ++s.coverage_mismatch_off_edge;
          if (s.coverage_mismatch_off_edge <= 5)
            std::printf("  off-edge coverage mismatch at (%d, %d): cpu %.5f osmesa %.5f\n", u, v, zc[p], zg[p]);
        }
        continue;
      }
      if (!a) continue;
      ++s.both;
      const double d = double(zc[p]) - double(zg[p]);
      sum += d;
      s.max_dz = std::max(s.max_dz, std::abs(d));
      s.depth_ok += std::abs(d) < 1e-3;
      s.label_ok += lc[p] == lg[p];
    }
  s.mean_signed_dz = s.both ? sum / double(s.both) : 0;
  return s;
}

class RenderAgreement : public ::testing::Test {
 protected:
  void SetUp() override {
    cpu_ = srp::make_renderer(srp::RenderBackend::Cpu, 1);
    gl_ = srp::make_renderer(srp::RenderBackend::OSMesa);
  }

  // Renders with both backends over the same starting buffers, compares, records, asserts.
  Stats check(const std::string& name, const Camera& cam, const std::vector<RenderItem>& items,
              const std::vector<float>* bg_depth = nullptr, const std::vector<int32_t>* bg_labels = nullptr) {
    const size_t n = size_t(cam.width) * cam.height;
    std::vector<float> zc = bg_depth ? *bg_depth : std::vector<float>(n, 0.f);
    std::vector<int32_t> lc = bg_labels ? *bg_labels : std::vector<int32_t>(n, -1);
    std::vector<float> zg = zc;
    std::vector<int32_t> lg = lc;
    cpu_->render(cam, items.data(), items.size(), zc.data(), lc.data());
    gl_->render(cam, items.data(), items.size(), zg.data(), lg.data());
    const Stats s = compare(cam, zc, lc, zg, lg);
    std::printf("[%s %dx%d] both %zu, cpu-only %zu, osmesa-only %zu, off-edge mismatches %zu, "
                "|dz| < 1 mm %.5f, labels %.5f, max |dz| %.3g m, mean dz(cpu-osmesa) %.3g m\n",
                name.c_str(), cam.width, cam.height, s.both, s.cpu_only, s.gl_only, s.coverage_mismatch_off_edge,
                s.depth_fraction(), s.label_fraction(), s.max_dz, s.mean_signed_dz);
    RecordProperty(name + "_depth_fraction", std::to_string(s.depth_fraction()));
    RecordProperty(name + "_label_fraction", std::to_string(s.label_fraction()));
    RecordProperty(name + "_max_dz_m", std::to_string(s.max_dz));
    RecordProperty(name + "_edge_only_coverage_diffs", std::to_string(s.cpu_only + s.gl_only));
    EXPECT_EQ(s.coverage_mismatch_off_edge, 0u) << name;
    EXPECT_GE(s.depth_fraction(), 0.995) << name;
    EXPECT_GE(s.label_fraction(), 0.995) << name;
    // The silhouettes are the only place the two may differ, and only by a thin fringe.
    EXPECT_LE(s.cpu_only + s.gl_only, s.both / 50 + 20) << name;
    return s;
  }

  std::unique_ptr<srp::DepthRenderer> cpu_, gl_;
};

// Several spheres and cubes at varied poses, overlapping in the image.
std::vector<RenderItem> primitive_scene(uint64_t seed, std::vector<Mesh>& meshes) {
  Lcg rng(seed);
  meshes.clear();
  meshes.reserve(8);
  for (int i = 0; i < 8; ++i) {
    const float size = float(rng.uniform(0.05, 0.16));
    meshes.push_back(i % 2 ? srp::test::make_sphere(size / 2, 16 + 4 * i, 24 + 6 * i) : srp::test::make_cube(size));
  }
  std::vector<RenderItem> items;
  for (int i = 0; i < 8; ++i) items.push_back({&meshes[size_t(i)], random_pose(rng, 0.5, 1.1, 0.25), i + 1});
  return items;
}

TEST_F(RenderAgreement, PrimitiveScenesFullImage) {
  std::vector<Mesh> meshes;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const auto items = primitive_scene(seed, meshes);
    const Stats s = check("primitives" + std::to_string(seed), vga(), items);
    EXPECT_GT(s.both, 10000u);
    // The scene must exercise occlusion: the objects drawn one by one cover more pixels in total
    // than the scene does.
    const Camera cam = vga();
    size_t single = 0;
    for (const RenderItem& item : items) {
      std::vector<float> z(size_t(cam.width) * cam.height, 0.f);
      std::vector<int32_t> l(z.size(), -1);
      gl_->render(cam, &item, 1, z.data(), l.data());
      single += size_t(std::count_if(z.begin(), z.end(), [](float d) { return d > 0; }));
    }
    std::printf("  seed %d: %zu pixels hidden by occlusion\n", int(seed), single - s.both - s.gl_only);
    EXPECT_GT(single, s.both + s.gl_only + 500) << "seed " << seed << " has too little occlusion";
  }
}

TEST_F(RenderAgreement, PrimitiveScenesRoiCrops) {
  std::vector<Mesh> meshes;
  const auto items = primitive_scene(2, meshes);
  const Camera full = vga();
  // Upsampled, downsampled, anisotropic and same-scale crops around the image centre.
  check("crop_up", full.crop(240, 160, 160, 120, 320, 240), items);
  check("crop_down", full.crop(100, 60, 400, 300, 100, 75), items);
  check("crop_aniso", full.crop(200, 180, 200, 100, 150, 120), items);
  check("crop_same", full.crop(250, 170, 128, 128, 128, 128), items);
}

TEST_F(RenderAgreement, CompositingOverABackground) {
  std::vector<Mesh> meshes;
  auto items = primitive_scene(3, meshes);
  const Camera cam = vga();
  // The background is the first half of the scene rendered by the CPU backend; both then composite
  // the second half over the same buffers.
  std::vector<float> bz(size_t(cam.width) * cam.height, 0.f);
  std::vector<int32_t> bl(bz.size(), -1);
  cpu_->render(cam, items.data(), 4, bz.data(), bl.data());
  const std::vector<RenderItem> rest(items.begin() + 4, items.end());
  check("composite", cam, rest, &bz, &bl);
}

TEST_F(RenderAgreement, LmoMeshes) {
  const std::string data = srp::test::shared_data_dir();
  const std::string models = data + "/lmo-models/models";
  if (data.empty() || !std::filesystem::is_directory(models)) GTEST_SKIP() << "no shared LM-O models";
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(models))
    if (e.path().extension() == ".ply") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  ASSERT_FALSE(paths.empty());
  std::vector<Mesh> meshes;
  for (const auto& p : paths) meshes.push_back(srp::load_mesh(p, 0.001));
  Lcg rng(42);
  for (int scene = 0; scene < 3; ++scene) {
    std::vector<RenderItem> items;
    for (size_t i = 0; i < meshes.size(); ++i)
      items.push_back({&meshes[i], random_pose(rng, 0.55, 1.0, 0.22), int32_t(i + 1)});
    check("lmo" + std::to_string(scene), vga(), items);
    if (scene == 0) {
      check("lmo_crop_up", vga().crop(220, 150, 200, 160, 400, 320), items);
      check("lmo_crop_down", vga().crop(160, 120, 320, 240, 80, 60), items);
    }
  }
}

}  // namespace
