// Catalog basics shared by both file formats: lookup, dispatch on the path, per-object finishing
// (validation, bounds, diameter, LODs) and symmetry matrices.
#include "model/catalog.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace srp {

int Catalog::index_of(int id) const {
  for (size_t i = 0; i < objects.size(); ++i)
    if (objects[i].id == id) return int(i);
  return -1;
}

void finish_object(ObjectModel& object, const CatalogOptions& options) {
  const std::string what = object.mesh_path.empty() ? "object " + std::to_string(object.id) : object.mesh_path;
  validate_mesh(object.mesh, what);
  object.bbox = object.mesh.bounds();
  object.diameter = object.mesh.diameter();

  std::vector<size_t> targets;
  for (size_t t : options.lod_triangles)
    if (t > 0) targets.push_back(t);
  std::sort(targets.begin(), targets.end(), std::greater<size_t>());
  object.lods.clear();
  object.lods.reserve(targets.size());
  for (size_t target : targets) {
    const Mesh& previous = object.lods.empty() ? object.mesh : object.lods.back();
    if (target >= previous.num_triangles()) {
      object.lods.push_back(previous);
      continue;
    }
    // Each level is simplified from the full mesh (errors do not compound), but never finer than
    // the level before it.
    Mesh lod = simplify_mesh(object.mesh, target);
    if (lod.num_triangles() > previous.num_triangles()) lod = previous;
    object.lods.push_back(std::move(lod));
  }
}

Pose symmetry_from_rowmajor(const double m[16], double unit_scale, const std::string& where) {
  for (int i = 0; i < 16; ++i)
    if (!std::isfinite(m[i])) fail(SRP_E_FORMAT, where + ": entry " + std::to_string(i) + " is not finite");
  const double last[4] = {0, 0, 0, 1};
  for (int i = 0; i < 4; ++i)
    if (std::abs(m[12 + i] - last[i]) > 1e-6) fail(SRP_E_FORMAT, where + ": last row must be 0 0 0 1");
  Eigen::Matrix3d r;
  r << m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10];
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-2 || r.determinant() < 0)
    fail(SRP_E_FORMAT, where + ": the 3x3 part is not a rotation");
  const double rr[9] = {m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]};
  const double t[3] = {m[3] * unit_scale, m[7] * unit_scale, m[11] * unit_scale};
  return pose_from_rt(rr, t);
}

bool is_identity_pose(const Pose& pose, double tolerance) {
  return (pose.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= tolerance &&
         pose.translation().cwiseAbs().maxCoeff() <= tolerance;
}

Catalog load_catalog(const std::string& path, const CatalogOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.empty()) fail(SRP_E_INVALID_ARG, "catalog path is empty");
  if (fs::is_directory(path, ec)) {
    if (fs::exists(fs::path(path) / "models_info.json", ec)) return load_bop_models(path, options);
    if (fs::exists(fs::path(path) / "catalog.json", ec))
      return load_catalog_json((fs::path(path) / "catalog.json").string(), options);
    fail(SRP_E_NOT_FOUND, path + ": directory holds neither models_info.json (BOP) nor catalog.json");
  }
  if (!fs::exists(path, ec)) fail(SRP_E_NOT_FOUND, path + ": no such catalog file or directory");
  if (fs::path(path).filename() == "models_info.json") {
    const fs::path dir = fs::path(path).parent_path();
    return load_bop_models(dir.empty() ? std::string(".") : dir.string(), options);
  }
  return load_catalog_json(path, options);
}

Pose grasp_frame(const Eigen::Vector3d& p, const Eigen::Vector3d& approach, const Eigen::Vector3d& across) {
  const Eigen::Vector3d z = approach.normalized();
  const Eigen::Vector3d x = (across - across.dot(z) * z).normalized();
  Pose g = Pose::Identity();
  g.linear().col(0) = x;
  g.linear().col(1) = z.cross(x);
  g.linear().col(2) = z;
  g.translation() = p;
  return g;
}

}  // namespace srp
