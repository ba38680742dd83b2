#include "support/test_support.hpp"

#include "core/error.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

namespace srp::test {

std::string scratch_dir(const std::string& name) {
  namespace fs = std::filesystem;
  // One folder per running test: ctest runs tests in parallel processes, so two tests of one
  // fixture must never share (and wipe) each other's scratch space.
  // Outside a test (a fixture's SetUpTestSuite) the suite name plus the process id is unique: ctest
  // runs each test of a suite in its own process, each with its own SetUpTestSuite.
  const ::testing::UnitTest* unit = ::testing::UnitTest::GetInstance();
  const ::testing::TestInfo* info = unit->current_test_info();
  const ::testing::TestSuite* suite = unit->current_test_suite();
  const std::string test = info    ? std::string(info->test_suite_name()) + "." + info->name()
                           : suite ? std::string(suite->name()) + ".suite-" + std::to_string(::getpid())
                                   : "no-test-" + std::to_string(::getpid());
  const fs::path dir = fs::current_path() / "test-work" / test / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string shared_data_dir() {
  namespace fs = std::filesystem;
  const char* env = std::getenv("SRP_SHARED_DATA");
  const fs::path dir = env ? fs::path(env) : fs::path(SRP_SHARED_DATA);
  return fs::is_directory(dir) ? fs::canonical(dir).string() : std::string();
}

void expect_error(const std::function<void()>& fn, srp_status code, const std::vector<std::string>& parts) {
  try {
    fn();
    ADD_FAILURE() << "no srp::Error thrown; expected status " << code;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    for (const std::string& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << "\n  lacks: " << p;
  }
}

Mesh make_cube(float side) {
  const float h = side / 2;
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h);
  // Faces as quads (outward CCW), split into two triangles each.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2])});
    m.triangles.push_back({uint32_t(q[0]), uint32_t(q[2]), uint32_t(q[3])});
  }
  return m;
}

Mesh make_sphere(float radius, int rings, int segments) {
  Mesh m;
  const float pi = 3.14159265358979f;
  m.vertices.emplace_back(0.f, 0.f, radius);
  for (int r = 1; r < rings; ++r) {
    const float th = pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const float ph = 2 * pi * s / segments;
      m.vertices.emplace_back(radius * std::sin(th) * std::cos(ph), radius * std::sin(th) * std::sin(ph),
                              radius * std::cos(th));
    }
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

}  // namespace srp::test
