// Scene JSON (src/io/scene_json.cpp): read, and when it parses, written back and read again.
#include "fuzz_common.hpp"
#include "io/scene_json.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  srp::fuzz::remove_scratch_at_exit();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = srp::fuzz::scratch_dir() + "/fuzz_scene.json";
  srp::fuzz::write_bytes(path, data, size);
  srp::fuzz::expect_only_srp_errors("read_scene_json", [&] {
    const srp::SceneFile file = srp::read_scene_json(path);
    // What was accepted must survive the round trip.
    const std::string again = srp::fuzz::scratch_dir() + "/fuzz_scene_again.json";
    srp::write_scene_json(file.scene, again);
    try {
      srp::read_scene_json(again);
    } catch (const srp::Error& e) {
      std::fprintf(stderr, "scene JSON round trip failed: %s\n", e.what());
      std::abort();
    }
  });
  return 0;
}
