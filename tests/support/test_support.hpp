// Helpers shared by the C++ tests: scratch directories, the shared data location, analytic meshes.
#pragma once

#include "model/mesh.hpp"

#include <srp/srp.h>

#include <functional>
#include <string>
#include <vector>

namespace srp::test {

// A fresh, empty directory test-work/<Suite.Test>/<name> under the working directory.
std::string scratch_dir(const std::string& name);
// ../shared/data when present, else "" (tests then GTEST_SKIP()).
std::string shared_data_dir();
// An axis-aligned cube of side `side` metres centred at the origin, 12 outward CCW triangles.
Mesh make_cube(float side);
// A UV sphere (closed, outward CCW) of `radius` with about 2 * rings * segments triangles.
Mesh make_sphere(float radius, int rings, int segments);

// fn() must throw srp::Error with `code` and a message containing every one of `parts` (gtest
// failures otherwise).
void expect_error(const std::function<void()>& fn, srp_status code, const std::vector<std::string>& parts);
inline void expect_error(const std::function<void()>& fn, srp_status code, const char* part) {
  expect_error(fn, code, std::vector<std::string>{part});
}

}  // namespace srp::test
