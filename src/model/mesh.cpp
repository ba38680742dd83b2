// Mesh loading (assimp), binary PLY writing, simplification (meshoptimizer) and basic geometry.
#include "model/mesh.hpp"

#include "core/error.hpp"
#include "model/ply_check.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unordered_map>

namespace srp {

Eigen::AlignedBox3d Mesh::bounds() const {
  Eigen::AlignedBox3d box;  // empty
  for (const Eigen::Vector3f& v : vertices) box.extend(v.cast<double>());
  return box;
}

namespace {

// Below this many vertices diameter() compares every pair (about 0.1 s at the limit).
constexpr size_t kExactDiameterLimit = 20000;

double exact_diameter(const std::vector<Eigen::Vector3f>& pts) {
  const Eigen::Index n = Eigen::Index(pts.size());
  if (n < 2) return 0.0;
  // Structure-of-arrays so that Eigen's packet max-reduction vectorises the inner loop (the
  // expression is fused: no temporaries). Squared distances in float suffice to pick the pair;
  // the winner is recomputed in double.
  Eigen::ArrayXf x(n), y(n), z(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = pts[size_t(i)].x(), y[i] = pts[size_t(i)].y(), z[i] = pts[size_t(i)].z();
  float best = -1;
  Eigen::Index bi = 0;
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    const Eigen::Index m = n - i - 1;
    const float d = ((x.tail(m) - x[i]).square() + (y.tail(m) - y[i]).square() + (z.tail(m) - z[i]).square()).maxCoeff();
    if (d > best) best = d, bi = i;
  }
  size_t bj = 0;
  double far = -1;
  for (size_t j = 0; j < pts.size(); ++j) {
    const double d = (pts[j].cast<double>() - pts[size_t(bi)].cast<double>()).squaredNorm();
    if (d > far) far = d, bj = j;
  }
  return (pts[size_t(bi)].cast<double>() - pts[bj].cast<double>()).norm();
}

}  // namespace

Eigen::Vector3d Mesh::surface_centroid() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double area = 0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = vertices[t[0]].cast<double>(), b = vertices[t[1]].cast<double>(),
                          c = vertices[t[2]].cast<double>();
    const double w = 0.5 * (b - a).cross(c - a).norm();
    sum += w * (a + b + c) / 3.0;
    area += w;
  }
  return area > 0 ? Eigen::Vector3d(sum / area) : bounds().center();
}

double Mesh::diameter() const {
  if (vertices.size() <= kExactDiameterLimit) return exact_diameter(vertices);
  // The two ends of the diameter are extreme along the direction joining them. Collecting the
  // extreme vertices along 256 well-spread directions (Fibonacci sphere) and comparing those
  // pairs finds a pair at least cos(max angular gap) ~ 0.996 of the true diameter.
  constexpr int kDirections = 256;
  std::vector<Eigen::Vector3f> extremes;
  extremes.reserve(2 * kDirections);
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < kDirections; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / kDirections;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const Eigen::Vector3f dir(float(r * std::cos(golden * k)), float(r * std::sin(golden * k)), float(z));
    size_t lo = 0, hi = 0;
    float lo_v = std::numeric_limits<float>::infinity(), hi_v = -lo_v;
    for (size_t i = 0; i < vertices.size(); ++i) {
      const float d = vertices[i].dot(dir);
      if (d < lo_v) lo_v = d, lo = i;
      if (d > hi_v) hi_v = d, hi = i;
    }
    extremes.push_back(vertices[lo]);
    extremes.push_back(vertices[hi]);
  }
  return exact_diameter(extremes);
}

void validate_mesh(const Mesh& mesh, const std::string& what) {
  if (mesh.triangles.empty()) fail(SRP_E_FORMAT, what + ": mesh has no triangles");
  if (!mesh.colors.empty() && mesh.colors.size() != mesh.vertices.size())
    fail(SRP_E_FORMAT, what + ": " + std::to_string(mesh.colors.size()) + " colours for " +
                           std::to_string(mesh.vertices.size()) + " vertices");
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite())
      fail(SRP_E_FORMAT, what + ": vertex " + std::to_string(i) + " is not finite");
  const size_t n = mesh.vertices.size();
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (uint32_t idx : mesh.triangles[t])
      if (idx >= n)
        fail(SRP_E_FORMAT, what + ": triangle " + std::to_string(t) + " uses vertex " + std::to_string(idx) +
                               " of " + std::to_string(n));
}

namespace {

// A sub-mesh placed in the file's frame by the node hierarchy (one per node reference).
struct MeshInstance {
  unsigned mesh;
  aiMatrix4x4 to_file;
};

void collect_instances(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, int depth,
                       const std::string& path, std::vector<MeshInstance>& out) {
  if (depth > 256) fail(SRP_E_FORMAT, path + ": node hierarchy deeper than 256");
  const aiMatrix4x4 to_file = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    if (node.mMeshes[k] >= scene.mNumMeshes)
      fail(SRP_E_FORMAT, path + ": node '" + node.mName.C_Str() + "' uses mesh " + std::to_string(node.mMeshes[k]) +
                             " of " + std::to_string(scene.mNumMeshes));
    out.push_back({node.mMeshes[k], to_file});
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    if (node.mChildren[c]) collect_instances(scene, *node.mChildren[c], to_file, depth + 1, path, out);
}

// Vertices are welded when position and colour are bitwise equal (what STL and OBJ importers
// duplicate per face corner); normals and texture coordinates are not kept, so they do not split.
struct VertexKey {
  uint32_t bits[4];  // x, y, z as float bits; colour packed in the fourth
  bool operator==(const VertexKey& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
};
struct VertexKeyHash {
  size_t operator()(const VertexKey& k) const {
    uint64_t h = 1469598103934665603ull;
    for (uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
    return size_t(h);
  }
};

}  // namespace

Mesh load_mesh(const std::string& path, double unit_scale) {
  namespace fs = std::filesystem;
  if (!std::isfinite(unit_scale) || unit_scale <= 0)
    fail(SRP_E_INVALID_ARG, path + ": unit_scale must be finite and > 0 (got " + std::to_string(unit_scale) + ")");
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(SRP_E_NOT_FOUND, path + ": no such mesh file");
  if (!fs::is_regular_file(path, ec)) fail(SRP_E_IO, path + ": not a regular file");

  if (looks_like_ply(path)) check_ply_file(path);

  Assimp::Importer importer;
  // Only ValidateDataStructure runs inside assimp: it rejects what the importers let through (face
  // indices past the vertex count, say) with an error. Debian builds assimp with its internal
  // assertions on, and its Triangulate / JoinIdenticalVertices / PreTransformVertices steps abort
  // the process on some malformed inputs (found by fuzz_mesh), so those three jobs are done here:
  // node transforms baked into the vertices, polygons fan-triangulated (exact for the convex faces
  // of scanned and CAD meshes), identical vertices welded.
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (!scene) fail(SRP_E_FORMAT, path + ": " + importer.GetErrorString());

  std::vector<MeshInstance> instances;
  if (scene->mRootNode) collect_instances(*scene, *scene->mRootNode, aiMatrix4x4(), 0, path, instances);
  bool any_color = false;
  for (const MeshInstance& inst : instances) any_color |= scene->mMeshes[inst.mesh]->HasVertexColors(0);

  Mesh mesh;
  std::unordered_map<VertexKey, uint32_t, VertexKeyHash> welded;
  std::vector<uint32_t> remap;  // this instance's vertex -> welded index
  size_t raw_vertices = 0;
  for (const MeshInstance& inst : instances) {
    const aiMesh* am = scene->mMeshes[inst.mesh];
    if (!am) continue;
    const bool has_color = am->HasVertexColors(0);
    remap.assign(am->mNumVertices, 0);
    for (unsigned v = 0; v < am->mNumVertices; ++v, ++raw_vertices) {
      const aiVector3D p = inst.to_file * am->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        fail(SRP_E_FORMAT, path + ": vertex " + std::to_string(raw_vertices) + " is not finite");
      const Eigen::Vector3f pos(float(p.x * unit_scale), float(p.y * unit_scale), float(p.z * unit_scale));
      std::array<uint8_t, 3> c{200, 200, 200};  // sub-meshes without colour get neutral grey
      if (has_color) {
        const aiColor4D& a = am->mColors[0][v];
        const float ch[3] = {a.r, a.g, a.b};
        for (int k = 0; k < 3; ++k)
          c[size_t(k)] = uint8_t(std::lround(std::clamp(std::isfinite(ch[k]) ? ch[k] : 0.f, 0.f, 1.f) * 255.f));
      }
      VertexKey key{};
      std::memcpy(key.bits, pos.data(), 12);
      if (any_color) key.bits[3] = uint32_t(c[0]) | uint32_t(c[1]) << 8 | uint32_t(c[2]) << 16;
      const auto [it, added] = welded.emplace(key, uint32_t(mesh.vertices.size()));
      if (added) {
        mesh.vertices.push_back(pos);
        if (any_color) mesh.colors.push_back(c);
      }
      remap[v] = it->second;
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices < 3 || !face.mIndices) continue;  // points and lines
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= am->mNumVertices)
          fail(SRP_E_FORMAT, path + ": face " + std::to_string(f) + " of sub-mesh " + std::to_string(inst.mesh) +
                                 " uses vertex " + std::to_string(face.mIndices[k]) + " of " +
                                 std::to_string(am->mNumVertices));
      for (unsigned k = 1; k + 1 < face.mNumIndices; ++k)
        mesh.triangles.push_back({remap[face.mIndices[0]], remap[face.mIndices[k]], remap[face.mIndices[k + 1]]});
    }
  }
  if (mesh.triangles.empty()) fail(SRP_E_FORMAT, path + ": mesh has no triangles");
  validate_mesh(mesh, path);
  return mesh;
}

namespace {

void put_u32(std::string& out, uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(char((v >> (8 * k)) & 0xffu));
}
void put_f32(std::string& out, float f) {
  uint32_t bits;
  std::memcpy(&bits, &f, 4);
  put_u32(out, bits);  // explicit little-endian, whatever the host
}

}  // namespace

void write_ply(const Mesh& mesh, const std::string& path, double unit_scale) {
  if (!std::isfinite(unit_scale) || unit_scale <= 0)
    fail(SRP_E_INVALID_ARG, path + ": unit_scale must be finite and > 0 (got " + std::to_string(unit_scale) + ")");
  validate_mesh(mesh, path);
  const bool color = !mesh.colors.empty();
  std::string out;
  out += "ply\nformat binary_little_endian 1.0\ncomment written by libsrp\n";
  out += "element vertex " + std::to_string(mesh.vertices.size()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  if (color) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(mesh.triangles.size()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  out.reserve(out.size() + mesh.vertices.size() * 15 + mesh.triangles.size() * 13);
  const bool unit = unit_scale == 1.0;  // keep the floats bit-exact in metres
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k)
      put_f32(out, unit ? mesh.vertices[i][k] : float(double(mesh.vertices[i][k]) / unit_scale));
    if (color)
      for (uint8_t c : mesh.colors[i]) out.push_back(char(c));
  }
  for (const auto& t : mesh.triangles) {
    out.push_back(char(3));
    for (uint32_t idx : t) put_u32(out, idx);
  }
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) fail(SRP_E_IO, path + ": cannot open for writing");
  f.write(out.data(), std::streamsize(out.size()));
  f.close();
  if (!f) fail(SRP_E_IO, path + ": write failed");
}

Mesh simplify_mesh(const Mesh& mesh, size_t target_triangles) {
  if (target_triangles == 0) fail(SRP_E_INVALID_ARG, "simplify_mesh: target_triangles must be > 0");
  validate_mesh(mesh, "simplify_mesh");
  if (mesh.triangles.size() <= target_triangles) return mesh;

  std::vector<unsigned> indices(mesh.triangles.size() * 3);
  std::memcpy(indices.data(), mesh.triangles.data(), indices.size() * sizeof(unsigned));
  const float* positions = mesh.vertices[0].data();
  const size_t target_index = target_triangles * 3;
  std::vector<unsigned> out(indices.size());
  // The triangle count is the goal, so the error bound is left wide open (1 = the mesh extent);
  // the quadric simplifier still collapses the cheapest edges first.
  size_t n = meshopt_simplify(out.data(), indices.data(), indices.size(), positions, mesh.vertices.size(),
                              sizeof(Eigen::Vector3f), target_index, 1.0f, 0, nullptr);
  if (n > 2 * target_index) {
    // Topology (borders, non-manifold seams in scans) blocked the edge collapses: the sloppy
    // simplifier clusters vertices regardless of topology.
    std::vector<unsigned> sloppy(indices.size());
    const size_t m = meshopt_simplifySloppy(sloppy.data(), indices.data(), indices.size(), positions,
                                            mesh.vertices.size(), sizeof(Eigen::Vector3f), target_index, 1.0f, nullptr);
    if (m >= 3 && m < n) {
      out.swap(sloppy);
      n = m;
    }
  }
  if (n < 3) return mesh;  // nothing usable came out: keep the full mesh rather than an empty one

  // Keep used vertices only, numbered in order of first use (deterministic), with their colours.
  Mesh result;
  std::vector<uint32_t> remap(mesh.vertices.size(), UINT32_MAX);
  const bool color = !mesh.colors.empty();
  result.triangles.reserve(n / 3);
  for (size_t t = 0; t + 2 < n; t += 3) {
    if (out[t] == out[t + 1] || out[t + 1] == out[t + 2] || out[t] == out[t + 2]) continue;
    std::array<uint32_t, 3> tri;
    for (int k = 0; k < 3; ++k) {
      const unsigned v = out[t + size_t(k)];
      if (remap[v] == UINT32_MAX) {
        remap[v] = uint32_t(result.vertices.size());
        result.vertices.push_back(mesh.vertices[v]);
        if (color) result.colors.push_back(mesh.colors[v]);
      }
      tri[size_t(k)] = remap[v];
    }
    result.triangles.push_back(tri);
  }
  if (result.triangles.empty()) return mesh;
  return result;
}

}  // namespace srp
