#include "model/mesh_bvh.hpp"

#include <vector>

namespace srp {

std::shared_ptr<MeshBvh> build_mesh_bvh(const Mesh& mesh) {
  std::vector<fcl::Vector3d> v;
  v.reserve(mesh.vertices.size());
  for (const auto& p : mesh.vertices) v.push_back(p.cast<double>());
  std::vector<fcl::Triangle> t;
  t.reserve(mesh.triangles.size());
  for (const auto& tri : mesh.triangles) t.emplace_back(tri[0], tri[1], tri[2]);
  auto bvh = std::make_shared<MeshBvh>();
  bvh->beginModel(int(t.size()), int(v.size()));
  bvh->addSubModel(v, t);
  bvh->endModel();
  return bvh;
}

}  // namespace srp
