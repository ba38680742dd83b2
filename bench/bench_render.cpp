// Render throughput: the CPU rasterizer (one thread, and CpuRenderer over 2 threads) and
// the OSMesa reference, at 640x480, 160x120 (the whole image at quarter resolution) and a 100x100
// ROI around the object, for a ~5 000-triangle sphere and the LM-O driller with its LOD levels.
// Prints one JSON object. Usage: bench_render [--quick] [--only MESH/VIEW-substring]
#include "core/camera.hpp"
#include "model/mesh.hpp"
#include "render/cpu_rasterizer.hpp"
#include "render/renderer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

// A closed UV sphere (outward CCW), 2 * segments * (rings - 1) triangles.
srp::Mesh sphere(float radius, int rings, int segments) {
  srp::Mesh m;
  const double pi = 3.14159265358979323846;
  m.vertices.emplace_back(0.f, 0.f, radius);
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double th = pi * r / rings, ph = 2 * pi * s / segments;
      m.vertices.emplace_back(float(radius * std::sin(th) * std::cos(ph)),
                              float(radius * std::sin(th) * std::sin(ph)), float(radius * std::cos(th)));
    }
  m.vertices.emplace_back(0.f, 0.f, -radius);
  const uint32_t south = uint32_t(m.vertices.size() - 1);
  auto ring = [&](int r, int s) { return uint32_t(1 + (r - 1) * segments + (s % segments)); };
  for (int s = 0; s < segments; ++s) m.triangles.push_back({0, ring(1, s), ring(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      m.triangles.push_back({ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
      m.triangles.push_back({ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
    }
  for (int s = 0; s < segments; ++s) m.triangles.push_back({south, ring(rings - 1, s + 1), ring(rings - 1, s)});
  return m;
}

srp::Camera lmo_camera() {
  srp::Camera c;
  c.fx = 572.4;
  c.fy = 573.6;
  c.cx = 325.3;
  c.cy = 242.0;
  c.width = 640;
  c.height = 480;
  return c;
}

// A square box (full-image pixels) around the projected bounding box of the posed mesh.
srp::Camera roi_camera(const srp::Camera& full, const srp::Mesh& mesh, const Eigen::Isometry3f& pose, int out) {
  double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
  for (const auto& p : mesh.vertices) {
    const Eigen::Vector2d uv = full.project((pose * p).cast<double>());
    umin = std::min(umin, uv.x());
    umax = std::max(umax, uv.x());
    vmin = std::min(vmin, uv.y());
    vmax = std::max(vmax, uv.y());
  }
  const int side = int(std::ceil(std::max(umax - umin, vmax - vmin))) + 4;
  const int x0 = int(std::floor((umin + umax) / 2)) - side / 2;
  const int y0 = int(std::floor((vmin + vmax) / 2)) - side / 2;
  return full.crop(x0, y0, side, side, out, out);
}

struct Buffers {
  std::vector<float> depth;
  std::vector<int32_t> labels;
  explicit Buffers(const srp::Camera& c) : depth(size_t(c.width) * c.height), labels(depth.size()) {}
  void clear() {
    std::fill(depth.begin(), depth.end(), 0.f);
    std::fill(labels.begin(), labels.end(), -1);
  }
};

double thread_cpu_s() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct PerCall {
  double wall_s, cpu_s;  // cpu: this thread's CPU time
};

// Time per call of fn over batches of ~2 ms for at least min_s in all (after a warm-up): the fastest
// batch, which on a shared, loaded machine is the closest to the uncontended cost (interruptions
// and a partner's cache pollution only ever add time).
PerCall time_per_call(const std::function<void()>& fn, double min_s) {
  fn();
  size_t batch = 1;
  for (;;) {  // calibrate the batch size
    const auto t0 = Clock::now();
    for (size_t i = 0; i < batch; ++i) fn();
    if (std::chrono::duration<double>(Clock::now() - t0).count() > 2e-3 || batch > (1u << 20)) break;
    batch *= 2;
  }
  PerCall best{1e30, 1e30};
  const auto start = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - start).count() < min_s) {
    const auto t0 = Clock::now();
    const double c0 = thread_cpu_s();
    for (size_t i = 0; i < batch; ++i) fn();
    const double c = (thread_cpu_s() - c0) / double(batch);
    const double w = std::chrono::duration<double>(Clock::now() - t0).count() / double(batch);
    best.wall_s = std::min(best.wall_s, w);
    best.cpu_s = std::min(best.cpu_s, c);
  }
  return best;
}

double round2(double x) { return std::round(x * 100) / 100; }

// Render-only time: the per-render buffer clear is timed separately and subtracted. For the
// single-threaded CPU backend the CPU time of the calling thread is the per-core cost
// ("us_per_render"); wall time is reported too. For multi-threaded or out-of-thread backends only
// wall time means anything.
json measure(const srp::Camera& cam, double min_s, bool single_thread,
             const std::function<void(Buffers&)>& render) {
  Buffers buf(cam);
  const PerCall with_clear = time_per_call([&] { buf.clear(); render(buf); }, min_s);
  size_t covered = 0;
  for (float d : buf.depth) covered += d > 0;
  const PerCall clear = time_per_call([&] { buf.clear(); }, std::min(min_s, 0.1));
  const double wall_us = std::max(0.0, with_clear.wall_s - clear.wall_s) * 1e6;
  const double cpu_us = std::max(0.0, with_clear.cpu_s - clear.cpu_s) * 1e6;
  const double us = single_thread ? cpu_us : wall_us;
  return json{{"us_per_render", round2(us)},
              {"renders_per_s", us > 0 ? std::round(1e6 / us) : 0.0},
              {"wall_us_per_render", round2(wall_us)},
              {"clock", single_thread ? "thread_cpu" : "wall"},
              {"clear_us", round2(clear.wall_s * 1e6)},
              {"covered_px", covered}};
}

// Pixels where exactly one backend draws, and the share of commonly covered pixels within 1 mm.
json agreement(const srp::Camera& cam, const srp::RenderItem& item, srp::DepthRenderer& ref) {
  Buffers a(cam), b(cam);
  a.clear();
  b.clear();
  srp::Rasterizer r;
  r.rasterize(cam, &item, 1, a.depth.data(), a.labels.data());
  ref.render(cam, &item, 1, b.depth.data(), b.labels.data());
  size_t only_one = 0, both = 0, within = 0;
  double max_dz = 0;
  for (size_t i = 0; i < a.depth.size(); ++i) {
    const bool ca = a.depth[i] > 0, cb = b.depth[i] > 0;
    if (ca != cb) ++only_one;
    if (ca && cb) {
      ++both;
      const double dz = std::abs(double(a.depth[i]) - b.depth[i]);
      within += dz < 1e-3;
      max_dz = std::max(max_dz, dz);
    }
  }
  return json{{"coverage_mismatch_px", only_one},
              {"both_px", both},
              {"frac_within_1mm", both ? double(within) / double(both) : 0.0},
              {"max_abs_dz_m", max_dz}};
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string only;  // run only the cases whose "mesh/view" contains this
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc) {
      only = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--quick] [--only MESH/VIEW-substring]\n", argv[0]);
      return 2;
    }
  }
  const double min_s = quick ? 0.05 : 0.3;
  setenv("LP_NUM_THREADS", "0", 0);  // llvmpipe is fastest single-threaded for small renders

  json out;
  out["quick"] = quick;
  std::unique_ptr<srp::DepthRenderer> osmesa;
  try {
    osmesa = srp::make_renderer(srp::RenderBackend::OSMesa);
  } catch (const std::exception& e) {
    out["osmesa_error"] = e.what();
  }
  srp::CpuRenderer cpu2(2);
  srp::Rasterizer cpu1;

  struct Model {
    std::string name;
    srp::Mesh mesh;
    Eigen::Isometry3f pose;
  };
  std::vector<Model> models;
  // A generic view: tilted 30 degrees about x, 20 about y, 0.9 m in front of the camera.
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  pose.linear() = (Eigen::AngleAxisf(0.52f, Eigen::Vector3f::UnitX()) *
                   Eigen::AngleAxisf(0.35f, Eigen::Vector3f::UnitY()))
                      .toRotationMatrix();
  pose.translation() = Eigen::Vector3f(0.02f, -0.01f, 0.9f);
  const srp::Mesh sph = sphere(0.15f, 50, 51);
  models.push_back({"sphere_" + std::to_string(sph.num_triangles()), sph, pose});
  models.push_back({"sphere_lod1000", srp::simplify_mesh(sph, 1000), pose});
  models.push_back({"sphere_lod300", srp::simplify_mesh(sph, 300), pose});

  const std::string driller = std::string(SRP_SHARED_DATA) + "/lmo-models/models/obj_000008.ply";
  if (std::filesystem::exists(driller)) {
    srp::Mesh d = srp::load_mesh(driller, 0.001);
    // Centre it on its bounding box so that the pose places the object, not its file origin.
    const Eigen::Vector3f centre = d.bounds().center().cast<float>();
    Eigen::Isometry3f dp = pose;
    dp.translation() -= dp.linear() * centre;
    models.push_back({"driller_" + std::to_string(d.num_triangles()), d, dp});
    models.push_back({"driller_lod1000", srp::simplify_mesh(d, 1000), dp});
    models.push_back({"driller_lod300", srp::simplify_mesh(d, 300), dp});
  } else {
    out["driller"] = json{{"skipped", "not found: " + driller}};
  }

  const srp::Camera full = lmo_camera();
  const srp::Camera quarter = full.crop(0, 0, 640, 480, 160, 120);
  json cases = json::array();
  for (const Model& m : models) {
    srp::RenderItem item;
    item.mesh = &m.mesh;
    item.camera_from_object = m.pose;
    item.label = 1;
    const srp::Camera roi = roi_camera(full, m.mesh, m.pose, 100);
    const std::pair<std::string, srp::Camera> views[] = {{"640x480", full}, {"160x120", quarter}, {"roi100", roi}};
    for (const auto& [vname, cam] : views) {
      if (!only.empty() && (m.name + "/" + vname).find(only) == std::string::npos) continue;
      json c{{"mesh", m.name}, {"triangles", m.mesh.num_triangles()}, {"view", vname}};
      c["cpu_1thread"] = measure(cam, min_s, true, [&](Buffers& b) {
        cpu1.rasterize(cam, &item, 1, b.depth.data(), b.labels.data());
      });
      // Every view: CpuRenderer keeps small renders on the calling thread, and 2 threads must never
      // be markedly slower than 1 (compare with cpu_1thread's wall_us_per_render).
      c["cpu_2threads"] = measure(cam, min_s, false, [&](Buffers& b) {
        cpu2.render(cam, &item, 1, b.depth.data(), b.labels.data());
      });
      if (osmesa) {
        try {
          c["osmesa"] = measure(cam, min_s, false, [&](Buffers& b) {
            osmesa->render(cam, &item, 1, b.depth.data(), b.labels.data());
          });
          c["agreement_vs_osmesa"] = agreement(cam, item, *osmesa);
        } catch (const std::exception& e) {
          c["osmesa"] = json{{"unavailable", e.what()}};
        }
      } else {
        c["osmesa"] = "unavailable";
      }
      cases.push_back(c);
    }
  }
  out["cases"] = cases;
  std::cout << out.dump(2) << std::endl;
  return 0;
}
