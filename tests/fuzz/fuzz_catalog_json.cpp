// Catalog JSON (src/model/catalog_json.cpp): the input is a catalog.json next to the built-in
// tableware meshes, so that well-formed inputs reach mesh loading and object finishing too.
#include "fuzz_common.hpp"
#include "model/catalog.hpp"
#include "model/tableware.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  srp::fuzz::remove_scratch_at_exit();
  srp::write_tableware(srp::fuzz::scratch_dir());  // PLYs + catalog.json
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = srp::fuzz::scratch_dir() + "/fuzz_catalog.json";
  srp::fuzz::write_bytes(path, data, size);
  srp::fuzz::expect_only_srp_errors("load_catalog_json", [&] {
    srp::CatalogOptions options;
    options.lod_triangles = {64};  // one cheap LOD keeps the simplifier in the loop
    srp::load_catalog_json(path, options);
  });
  return 0;
}
