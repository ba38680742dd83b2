// BOP scene files (src/io/bop.cpp): each input is read as scene_camera.json, scene_gt.json and
// scene_gt_info.json in turn.
#include "fuzz_common.hpp"
#include "io/bop.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  srp::fuzz::remove_scratch_at_exit();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = srp::fuzz::scratch_dir() + "/fuzz_bop.json";
  srp::fuzz::write_bytes(path, data, size);
  srp::fuzz::expect_only_srp_errors("read_scene_camera", [&] { srp::read_scene_camera(path); });
  srp::fuzz::expect_only_srp_errors("read_scene_gt", [&] { srp::read_scene_gt(path); });
  srp::fuzz::expect_only_srp_errors("read_scene_gt_info", [&] { srp::read_scene_gt_info(path); });
  return 0;
}
