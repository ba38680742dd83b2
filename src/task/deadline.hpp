// A wall-clock budget shared by grounding and search, so that one time limit bounds the whole call
// (scene graphs, grounding and search) rather than the search alone.
#pragma once

#include <chrono>

namespace srp::task {

struct Deadline {
  using Clock = std::chrono::steady_clock;
  Clock::time_point start = Clock::now();
  double limit_s = 0;  // <= 0: no limit

  double elapsed_s() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
  bool passed() const { return limit_s > 0 && elapsed_s() > limit_s; }
};

}  // namespace srp::task
