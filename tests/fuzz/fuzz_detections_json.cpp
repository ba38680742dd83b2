// Detections JSON (src/perceive/detections.cpp): parsed from memory, then validated against a
// 640x480 image and the built-in tableware catalog as srp_estimate's inputs are.
#include "fuzz_common.hpp"
#include "model/catalog.hpp"
#include "model/tableware.hpp"
#include "perceive/detections.hpp"

static const srp::Catalog* g_catalog = nullptr;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  srp::fuzz::remove_scratch_at_exit();
  srp::CatalogOptions options;
  options.lod_triangles.clear();
  g_catalog = new srp::Catalog(srp::load_catalog(srp::write_tableware(srp::fuzz::scratch_dir()), options));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  srp::fuzz::expect_only_srp_errors("parse_detections_json", [&] {
    std::vector<srp::Detection> d = srp::parse_detections_json(text, "fuzz.json");
    srp::validate_detections(d, 640, 480, *g_catalog, "fuzz.json");
    for (const srp::Detection& det : d) {
      (void)det.best_label();
      (void)det.best_score();
    }
    // What was accepted must survive the round trip.
    const std::string again = srp::detections_to_json(d);
    try {
      srp::parse_detections_json(again, "again.json");
    } catch (const srp::Error& e) {
      std::fprintf(stderr, "detections JSON round trip failed: %s\n", e.what());
      std::abort();
    }
  });
  return 0;
}
