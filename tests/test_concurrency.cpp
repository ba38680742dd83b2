// Concurrency and determinism through the C ABI (docs/testing.md): distinct handles (scenes,
// graphs, plans, renders, small estimates) used from several std::threads at once give exactly the
// serial results; a shared catalog and a shared domain are read concurrently; srp_last_error() is
// per thread; progress callbacks run on the calling thread; the log sink takes messages from many
// threads (and worker-pool threads) while it is being switched; a seeded srp_estimate is identical
// with threads = 1 and 2. Built into the TSan stage too (scripts/tsan.sh).
#include "core/log.hpp"
#include "core/thread_pool.hpp"
#include "support/test_support.hpp"

#include <srp/srp.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr int kThreads = 4;
constexpr int kW = 80, kH = 60;

std::string data_path(const char* name) { return std::string(SRP_SOURCE_DIR) + "/data/" + name; }

// Runs fn(t) on kThreads threads at once (started together) and joins them.
void run_parallel(const std::function<void(int)>& fn, int threads = kThreads) {
  std::atomic<int> ready{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      ready.fetch_add(1);
      while (ready.load() < threads) std::this_thread::yield();
      fn(t);
    });
  for (auto& th : pool) th.join();
}

srp_pose pose(double x, double y, double z, double qw = 1, double qx = 0, double qy = 0, double qz = 0) {
  srp_pose p;
  p.p[0] = x, p.p[1] = y, p.p[2] = z;
  p.q[0] = qw, p.q[1] = qx, p.q[2] = qy, p.q[3] = qz;
  return p;
}

srp_intrinsics small_camera() { return srp_intrinsics{75.0, 75.0, (kW - 1) / 2.0, (kH - 1) / 2.0, kW, kH}; }

struct Render {
  std::vector<float> depth;
  std::vector<int32_t> labels;
  bool operator==(const Render& o) const {
    return depth.size() == o.depth.size() && labels == o.labels &&
           std::memcmp(depth.data(), o.depth.data(), depth.size() * sizeof(float)) == 0;
  }
};

struct Estimate {
  srp_status status = SRP_E_INTERNAL;
  std::vector<srp_object_pose> objects;
  std::vector<double> log_likelihoods;
  bool operator==(const Estimate& o) const {
    if (status != o.status || objects.size() != o.objects.size() || log_likelihoods.size() != o.log_likelihoods.size())
      return false;
    for (size_t i = 0; i < objects.size(); ++i)
      if (std::memcmp(&objects[i], &o.objects[i], sizeof objects[i]) != 0) return false;
    return std::memcmp(log_likelihoods.data(), o.log_likelihoods.data(), log_likelihoods.size() * sizeof(double)) == 0;
  }
};

class Concurrency : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string dir = srp::test::scratch_dir("tableware");
    ASSERT_EQ(srp_tableware_write(dir.c_str(), &catalog_), SRP_OK) << srp_last_error();
    ASSERT_EQ(srp_domain_default(&domain_), SRP_OK) << srp_last_error();
  }
  static void TearDownTestSuite() {
    srp_domain_destroy(domain_);
    srp_catalog_destroy(catalog_);
    domain_ = nullptr;
    catalog_ = nullptr;
  }

  // Object `i` of the tableware in a small scene in front of the camera, varied by `variant`.
  static std::vector<srp_placement> placements(int variant) {
    std::vector<srp_placement> p;
    const double yaw = 0.3 * variant;
    p.push_back({7, pose(-0.05 + 0.01 * variant, 0.0, 0.7, std::cos(yaw / 2), 0, 0, std::sin(yaw / 2))});
    p.push_back({4, pose(0.08, 0.03, 0.8 + 0.02 * variant, std::cos(0.4), std::sin(0.4), 0, 0)});
    p.push_back({2, pose(0.0, 0.1, 1.0)});
    return p;
  }

  static Render render(const std::vector<srp_placement>& p, srp_render_backend backend, int threads) {
    Render r;
    r.depth.assign(kW * kH, -1.f);
    r.labels.assign(kW * kH, -7);
    srp_render_options o;
    srp_render_options_init(&o);
    o.backend = backend;
    o.threads = threads;
    srp_render_output out{};
    out.depth = r.depth.data();
    out.depth_capacity = r.depth.size();
    out.labels = r.labels.data();
    out.labels_capacity = r.labels.size();
    const srp_intrinsics k = small_camera();
    EXPECT_EQ(srp_render(catalog_, &k, p.data(), p.size(), &o, &out), SRP_OK) << srp_last_error();
    return r;
  }

  // A frame of the box alone (F32 depth rendered from the catalog) with a detection around it.
  struct Frame {
    std::vector<float> depth;
    srp_frame frame;
    std::vector<srp_detection> detections;
  };
  static Frame box_frame(int variant) {
    Frame f;
    std::vector<srp_placement> p{{7, pose(0.01 * variant, -0.01, 0.6, std::cos(0.3), std::sin(0.3), 0, 0)},
                                 {4, pose(-0.12, 0.05, 0.7)}};
    const Render r = render(p, SRP_RENDER_CPU, 1);
    f.depth = r.depth;
    srp_frame_init(&f.frame);
    f.frame.intrinsics = small_camera();
    f.frame.depth.data = f.depth.data();
    f.frame.depth.width = kW;
    f.frame.depth.height = kH;
    f.frame.depth.stride_bytes = kW * int32_t(sizeof(float));
    f.frame.depth.format = SRP_DEPTH_F32;
    for (int label = 0; label < 2; ++label) {
      int x0 = kW, y0 = kH, x1 = -1, y1 = -1;
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
          if (r.labels[size_t(y * kW + x)] == label) {
            x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
          }
      EXPECT_GE(x1, x0) << "object " << label << " is not in the frame";
      srp_detection d{};
      d.x = x0 - 2, d.y = y0 - 2, d.width = x1 - x0 + 5, d.height = y1 - y0 + 5;
      d.label = p[size_t(label)].object_id;
      d.score = 0.9 - 0.1 * label;
      f.detections.push_back(d);
    }
    return f;
  }

  static Estimate estimate(const Frame& f, uint64_t seed, int threads, int num_objects = 1) {
    srp_estimate_options o;
    srp_estimate_options_init(&o);
    o.particles = 24;
    o.iterations = 12;
    o.seed = seed;
    o.threads = threads;
    Estimate e;
    srp_scene* scene = nullptr;
    e.status = srp_estimate(catalog_, &f.frame, f.detections.data(), f.detections.size(), num_objects, &o, &scene);
    if (e.status != SRP_OK) return e;
    int32_t n = 0;
    EXPECT_EQ(srp_scene_count(scene, &n), SRP_OK);
    for (int32_t i = 0; i < n; ++i) {
      srp_object_pose op{};
      EXPECT_EQ(srp_scene_get(scene, i, &op), SRP_OK);
      e.objects.push_back(op);
    }
    srp_estimate_info info{};
    info.struct_size = sizeof info;
    EXPECT_EQ(srp_scene_estimate_info(scene, &info), SRP_OK);
    for (int32_t h = 0; h < info.num_hypotheses; ++h) {
      double ll = 0;
      EXPECT_EQ(srp_scene_hypothesis_log_likelihood(scene, h, &ll), SRP_OK);
      e.log_likelihoods.push_back(ll);
    }
    srp_scene_destroy(scene);
    return e;
  }

  // Scene JSON, graph JSON, plan actions and problem PDDL of the tray task, all from fresh handles.
  static std::string plan_digest(const srp_domain* domain, srp_planner planner) {
    std::string out;
    srp_scene *init = nullptr, *goal = nullptr;
    EXPECT_EQ(srp_scene_load_json(data_path("tray_init.json").c_str(), &init), SRP_OK) << srp_last_error();
    EXPECT_EQ(srp_scene_load_json(data_path("tray_goal.json").c_str(), &goal), SRP_OK) << srp_last_error();
    auto text = [&](auto fn) {
      size_t needed = 0;
      fn(nullptr, size_t(0), &needed);
      std::string s(needed, '\0');
      EXPECT_EQ(fn(s.data(), s.size(), &needed), SRP_OK) << srp_last_error();
      return s;
    };
    out += text([&](char* b, size_t c, size_t* n) { return srp_scene_to_json(init, b, c, n); });
    srp_scene_graph* graph = nullptr;
    EXPECT_EQ(srp_scene_graph_build(catalog_, goal, nullptr, &graph), SRP_OK) << srp_last_error();
    out += text([&](char* b, size_t c, size_t* n) { return srp_scene_graph_to_json(graph, b, c, n); });
    srp_scene_graph_destroy(graph);
    srp_plan_options o;
    srp_plan_options_init(&o);
    o.planner = planner;
    srp_task_plan* plan = nullptr;
    EXPECT_EQ(srp_plan(catalog_, init, goal, domain, &o, &plan), SRP_OK) << srp_last_error();
    int32_t n = 0;
    EXPECT_EQ(srp_task_plan_action_count(plan, &n), SRP_OK);
    for (int32_t i = 0; i < n; ++i) {
      srp_plan_action a{};
      a.struct_size = sizeof a;
      EXPECT_EQ(srp_task_plan_action(plan, i, &a), SRP_OK);
      out += std::string(a.text) + " -> " + a.establishes + "\n";
    }
    out += text([&](char* b, size_t c, size_t* needed) { return srp_task_plan_problem_pddl(plan, b, c, needed); });
    srp_task_plan_destroy(plan);
    srp_scene_destroy(init);
    srp_scene_destroy(goal);
    return out;
  }

  static srp_catalog* catalog_;
  static srp_domain* domain_;
};

srp_catalog* Concurrency::catalog_ = nullptr;
srp_domain* Concurrency::domain_ = nullptr;

TEST_F(Concurrency, RendersOnDistinctBuffersEqualSerial) {
  // CPU on the calling thread, CPU on the library's pool, and OSMesa (serialised on the catalog).
  const srp_render_backend backends[3] = {SRP_RENDER_CPU, SRP_RENDER_CPU, SRP_RENDER_OSMESA};
  const int threads[3] = {1, 2, 1};
  std::vector<Render> serial;
  for (int t = 0; t < kThreads; ++t)
    for (int b = 0; b < 3; ++b) serial.push_back(render(placements(t), backends[b], threads[b]));
  std::vector<Render> parallel(serial.size());
  run_parallel([&](int t) {
    for (int round = 0; round < 2; ++round)
      for (int b = 0; b < 3; ++b) parallel[size_t(t * 3 + b)] = render(placements(t), backends[b], threads[b]);
  });
  for (size_t i = 0; i < serial.size(); ++i) EXPECT_TRUE(serial[i] == parallel[i]) << "render " << i;
  // The CPU backends agree with each other whatever their thread count.
  EXPECT_TRUE(serial[0] == serial[1]);
}

TEST_F(Concurrency, ScenesGraphsAndPlansEqualSerialWithASharedCatalogAndDomain) {
  const srp_planner planners[kThreads] = {SRP_PLANNER_ASTAR, SRP_PLANNER_GBFS, SRP_PLANNER_ASTAR, SRP_PLANNER_BFS};
  std::vector<std::string> serial(kThreads), parallel(kThreads);
  for (int t = 0; t < kThreads; ++t) serial[size_t(t)] = plan_digest(t % 2 ? domain_ : nullptr, planners[t]);
  run_parallel([&](int t) { parallel[size_t(t)] = plan_digest(t % 2 ? domain_ : nullptr, planners[t]); });
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_FALSE(serial[size_t(t)].empty());
    EXPECT_EQ(serial[size_t(t)], parallel[size_t(t)]) << "thread " << t;
  }
}

TEST_F(Concurrency, SharedCatalogAndDomainReadConcurrently) {
  int32_t count = 0;
  ASSERT_EQ(srp_catalog_count(catalog_, &count), SRP_OK);
  size_t needed = 0;
  srp_domain_to_pddl(domain_, nullptr, 0, &needed);
  std::string pddl(needed, '\0');
  ASSERT_EQ(srp_domain_to_pddl(domain_, pddl.data(), pddl.size(), &needed), SRP_OK);
  std::atomic<int> mismatches{0};
  run_parallel([&](int t) {
    for (int round = 0; round < 50; ++round) {
      for (int32_t i = 0; i < count; ++i) {
        srp_object_info info{};
        info.struct_size = sizeof info;
        int32_t index = -1;
        if (srp_catalog_object_info(catalog_, i, &info) != SRP_OK) ++mismatches;
        if (srp_catalog_find(catalog_, info.id, &index) != SRP_OK || index != i) ++mismatches;
        srp_pose g;
        if (info.num_grasps > 0 && srp_catalog_grasp(catalog_, i, (round + t) % info.num_grasps, &g) != SRP_OK)
          ++mismatches;
      }
      std::string mine(needed, '\0');
      if (srp_domain_to_pddl(domain_, mine.data(), mine.size(), nullptr) != SRP_OK || mine != pddl) ++mismatches;
    }
  });
  EXPECT_EQ(mismatches.load(), 0);
}

TEST_F(Concurrency, LastErrorIsPerThread) {
  std::atomic<int> wrong{0};
  run_parallel([&](int t) {
    for (int round = 0; round < 200; ++round) {
      int32_t index = 0;
      const int32_t id = 1000 + t;  // not in the catalog: the message names this thread's id
      if (srp_catalog_find(catalog_, id, &index) != SRP_E_NOT_FOUND) ++wrong;
      std::this_thread::yield();
      if (std::strstr(srp_last_error(), std::to_string(id).c_str()) == nullptr) ++wrong;
      srp_clear_error();
      if (srp_last_error()[0] != '\0') ++wrong;
    }
  });
  EXPECT_EQ(wrong.load(), 0);
}

TEST_F(Concurrency, EstimatesOnDistinctThreadsEqualSerial) {
  std::vector<Frame> frames;
  for (int t = 0; t < kThreads; ++t) frames.push_back(box_frame(t));
  std::vector<Estimate> serial, parallel(kThreads);
  for (int t = 0; t < kThreads; ++t) serial.push_back(estimate(frames[size_t(t)], 11 + uint64_t(t), 1));
  run_parallel([&](int t) { parallel[size_t(t)] = estimate(frames[size_t(t)], 11 + uint64_t(t), 1); });
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(serial[size_t(t)].status, SRP_OK);
    EXPECT_TRUE(serial[size_t(t)] == parallel[size_t(t)]) << "estimate " << t;
  }
}

TEST_F(Concurrency, SeededEstimateIsIdenticalWithOneAndTwoThreads) {
  // Two objects, two candidates: several hypotheses for the threads to share out.
  const Frame f = box_frame(1);
  for (uint64_t seed : {1u, 99u}) {
    const Estimate one = estimate(f, seed, 1, 2), two = estimate(f, seed, 2, 2);
    ASSERT_EQ(one.status, SRP_OK) << srp_last_error();
    EXPECT_EQ(one.objects.size(), 2u);
    EXPECT_TRUE(one == two) << "seed " << seed;
    const Estimate again = estimate(f, seed, 2, 2);
    EXPECT_TRUE(two == again) << "seed " << seed << " (two threads, twice)";
  }
}

TEST_F(Concurrency, ProgressCallbacksRunOnTheCallingThread) {
  struct Progress {
    std::thread::id caller;
    int calls = 0, wrong_thread = 0, out_of_order = 0;
    double last = -1;
  };
  const Frame f = box_frame(0);
  std::vector<Progress> progress(kThreads);
  run_parallel([&](int t) {
    Progress& p = progress[size_t(t)];
    p.caller = std::this_thread::get_id();
    srp_estimate_options o;
    srp_estimate_options_init(&o);
    o.particles = 16;
    o.iterations = 8;
    o.threads = 2;
    o.progress_user = &p;
    o.progress = [](const srp_progress* pr, void* user) {
      auto* me = static_cast<Progress*>(user);
      ++me->calls;
      if (std::this_thread::get_id() != me->caller) ++me->wrong_thread;
      if (!(pr->fraction >= me->last && pr->fraction <= 1.0)) ++me->out_of_order;
      me->last = pr->fraction;
      return 0;
    };
    srp_scene* scene = nullptr;
    EXPECT_EQ(srp_estimate(catalog_, &f.frame, f.detections.data(), f.detections.size(), 2, &o, &scene), SRP_OK)
        << srp_last_error();
    srp_scene_destroy(scene);
  });
  for (const Progress& p : progress) {
    EXPECT_GT(p.calls, 0);
    EXPECT_EQ(p.wrong_thread, 0);
    EXPECT_EQ(p.out_of_order, 0);
  }
}

// The library's log sink (srp_set_log_callback's implementation): messages from many threads, the
// library's worker pool among them, while another thread switches the callback on and off.
TEST(ConcurrencyLog, SinkTakesMessagesFromManyThreadsWhileBeingSwitched) {
  struct Sink {
    std::atomic<int> calls{0}, empty{0}, concurrent{0};
    std::atomic<int> inside{0};
  } sink;
  const srp_log_fn fn = [](srp_log_level level, const char* message, void* user) {
    auto* s = static_cast<Sink*>(user);
    if (s->inside.fetch_add(1) != 0) ++s->concurrent;  // the sink serialises callbacks
    if (!message || !message[0] || level < SRP_LOG_DEBUG || level > SRP_LOG_ERROR) ++s->empty;
    ++s->calls;
    s->inside.fetch_sub(1);
  };
  srp::set_log_sink(fn, &sink, SRP_LOG_DEBUG);
  std::atomic<bool> stop{false};
  std::thread switcher([&] {
    for (int i = 0; !stop.load(); ++i) {
      srp::set_log_sink(i % 3 ? fn : nullptr, &sink, i % 2 ? SRP_LOG_DEBUG : SRP_LOG_WARN);
      std::this_thread::yield();
    }
  });
  run_parallel([&](int t) {
    for (int i = 0; i < 300; ++i) srp::log(i % 2 ? SRP_LOG_WARN : SRP_LOG_DEBUG, "thread " + std::to_string(t));
  });
  {
    srp::ThreadPool pool(3);
    pool.parallel_for(200, 1, [&](size_t begin, size_t end, int slot) {
      for (size_t i = begin; i < end; ++i)
        srp::log(SRP_LOG_ERROR, "worker " + std::to_string(slot) + " item " + std::to_string(i));
    });
  }
  stop = true;
  switcher.join();
  srp::set_log_sink(fn, &sink, SRP_LOG_DEBUG);
  const int before = sink.calls.load();
  run_parallel([&](int t) { srp::log(SRP_LOG_INFO, "last " + std::to_string(t)); });
  EXPECT_EQ(sink.calls.load(), before + kThreads);
  srp::set_log_sink(nullptr, nullptr, SRP_LOG_OFF);
  srp::log(SRP_LOG_ERROR, "dropped");
  EXPECT_EQ(sink.calls.load(), before + kThreads);
  EXPECT_EQ(sink.empty.load(), 0);
  EXPECT_EQ(sink.concurrent.load(), 0);
}

}  // namespace
