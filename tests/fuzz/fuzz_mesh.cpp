// Mesh loading through assimp (src/model/mesh.cpp). The first byte picks the file extension (PLY,
// OBJ, STL, OFF); the rest is the file. Accepted meshes are simplified and measured as a catalog
// would (finish_object's steps).
#include "fuzz_common.hpp"
#include "model/mesh.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  srp::fuzz::remove_scratch_at_exit();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 256 * 1024) return 0;
  static const char* const kExt[] = {".ply", ".obj", ".stl", ".off"};
  const std::string path = srp::fuzz::scratch_dir() + "/fuzz_mesh" + kExt[data[0] % 4];
  srp::fuzz::write_bytes(path, data + 1, size - 1);
  srp::fuzz::expect_only_srp_errors("load_mesh", [&] {
    const srp::Mesh mesh = srp::load_mesh(path, 0.001);
    srp::validate_mesh(mesh, "fuzz mesh");
    (void)mesh.bounds();
    if (mesh.num_vertices() < 5000) (void)mesh.diameter();
    if (mesh.num_triangles() > 8) srp::validate_mesh(srp::simplify_mesh(mesh, mesh.num_triangles() / 2), "simplified");
  });
  return 0;
}
