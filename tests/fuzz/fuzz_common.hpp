// Shared helpers of the libFuzzer targets (docs/testing.md). A target feeds its input to one
// parser of outside input; the oracle is: no crash, no sanitizer report, and no exception other than
// srp::Error (anything else would reach the C boundary as SRP_E_INTERNAL, "a bug").
#pragma once

#include "core/error.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace srp::fuzz {

// Runs fn(); an srp::Error is the expected way to reject input, any other exception aborts (a finding).
template <class Fn>
void expect_only_srp_errors(const char* what, Fn&& fn) {
  try {
    fn();
  } catch (const srp::Error&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: exception other than srp::Error escaped: %s\n", what, e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "%s: unknown exception escaped\n", what);
    std::abort();
  }
}

// A scratch folder for this process (parallel fuzzers and ctest runs must not share one).
// Never destroyed: the atexit handler below still needs it after static destructors have run.
inline const std::string& scratch_dir() {
  static const std::string* dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    auto* d = new std::string(std::string(tmp && *tmp ? tmp : "/tmp") + "/srp-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(*d);
    return d;
  }();
  return *dir;
}

inline void write_bytes(const std::string& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

// Removes the scratch folder at exit (registered by the targets that use one).
inline void remove_scratch_at_exit() {
  static bool registered = false;
  if (registered) return;
  registered = true;
  std::atexit([] {
    std::error_code ec;
    std::filesystem::remove_all(scratch_dir(), ec);
  });
}

}  // namespace srp::fuzz
