// The BOP models folder reader: models_info.json + obj_XXXXXX.ply in millimetres (format notes
// at the top of catalog.hpp).
#include "core/error.hpp"
#include "model/bop_symmetries.hpp"
#include "model/catalog.hpp"

#include <cstdio>
#include <filesystem>

namespace srp {

namespace {

constexpr double kMillimetre = 0.001;

}  // namespace

Catalog load_bop_models(const std::string& directory, const CatalogOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string info_path = (fs::path(directory) / "models_info.json").string();
  if (!fs::exists(info_path, ec)) fail(SRP_E_NOT_FOUND, info_path + ": no such file (not a BOP models folder)");
  Catalog catalog;
  for (const auto& [id, info] : read_models_info(info_path)) {
    const std::string where = info_path + ": [\"" + std::to_string(id) + "\"]";
    ObjectModel o;
    o.id = id;
    char file[32];
    std::snprintf(file, sizeof file, "obj_%06d", id);
    o.name = file;
    if (info.contains("name")) {
      if (!info["name"].is_string()) fail(SRP_E_FORMAT, where + ".name: expected a string");
      o.name = info["name"].get<std::string>();
    }
    o.unit_scale = kMillimetre;
    parse_bop_symmetries(info, where, o);
    o.mesh_path = (fs::path(directory) / (std::string(file) + ".ply")).lexically_normal().string();
    if (!fs::exists(o.mesh_path, ec))
      fail(SRP_E_NOT_FOUND, where + ": no mesh file '" + o.mesh_path + "'");
    try {
      o.mesh = load_mesh(o.mesh_path, o.unit_scale);
      finish_object(o, options);
    } catch (const Error& e) {
      fail(e.code(), where + ": " + e.what());
    }
    catalog.objects.push_back(std::move(o));
  }
  return catalog;
}

}  // namespace srp
