// Object catalogs: load, the built-in tableware, and per-object queries.
#include "capi/guard.hpp"
#include "capi/handles.hpp"
#include "model/tableware.hpp"

#include <memory>

using srp::capi::guarded;
using srp::capi::require_not_null;

namespace {

srp::CatalogOptions catalog_options_from_c(const srp_catalog_options* in) {
  srp_catalog_options defaults;
  srp_catalog_options_init(&defaults);
  const srp_catalog_options o = srp::capi::read_versioned(in, defaults, "options");
  srp::CatalogOptions out;
  out.lod_triangles.clear();
  for (int i = 0; i < 4; ++i) {
    if (o.lod_triangles[i] < 0 || o.lod_triangles[i] > 100000000)
      srp::fail(SRP_E_INVALID_ARG, "options->lod_triangles[" + std::to_string(i) + "] is " +
                                       std::to_string(o.lod_triangles[i]) + " (expected 0..1e8)");
    if (o.lod_triangles[i] > 0) out.lod_triangles.push_back(size_t(o.lod_triangles[i]));
  }
  return out;
}

const srp::ObjectModel& object_at(const srp_catalog* catalog, int32_t index) {
  require_not_null(catalog, "catalog");
  const auto n = int32_t(catalog->catalog.objects.size());
  if (index < 0 || index >= n)
    srp::fail(SRP_E_INVALID_ARG, "index " + std::to_string(index) + " is outside 0.." + std::to_string(n - 1));
  return catalog->catalog.objects[size_t(index)];
}

}  // namespace

extern "C" {

SRP_API void srp_catalog_options_init(srp_catalog_options* options) {
  if (!options) return;
  *options = srp_catalog_options{};
  options->struct_size = sizeof(srp_catalog_options);
  options->lod_triangles[0] = 1000;
  options->lod_triangles[1] = 300;
}

SRP_API srp_status srp_catalog_load(const char* path, const srp_catalog_options* options, srp_catalog** out) {
  if (out) *out = nullptr;
  return guarded("srp_catalog_load", [&] {
    require_not_null(out, "out");
    require_not_null(path, "path");
    const srp::CatalogOptions opts = catalog_options_from_c(options);
    auto handle = std::make_unique<srp_catalog>();
    handle->catalog = srp::load_catalog(path, opts);
    *out = handle.release();
  });
}

SRP_API void srp_catalog_destroy(srp_catalog* catalog) { delete catalog; }

SRP_API srp_status srp_tableware_write(const char* directory, srp_catalog** out) {
  if (out) *out = nullptr;
  return guarded("srp_tableware_write", [&] {
    require_not_null(directory, "directory");
    const std::string catalog_path = srp::write_tableware(directory);
    if (out) {
      auto handle = std::make_unique<srp_catalog>();
      handle->catalog = srp::load_catalog(catalog_path);
      *out = handle.release();
    }
  });
}

SRP_API srp_status srp_catalog_count(const srp_catalog* catalog, int32_t* out_count) {
  return guarded("srp_catalog_count", [&] {
    require_not_null(catalog, "catalog");
    require_not_null(out_count, "out_count");
    *out_count = int32_t(catalog->catalog.objects.size());
  });
}

SRP_API srp_status srp_catalog_find(const srp_catalog* catalog, int32_t object_id, int32_t* out_index) {
  return guarded("srp_catalog_find", [&] {
    require_not_null(catalog, "catalog");
    require_not_null(out_index, "out_index");
    const int i = catalog->catalog.index_of(object_id);
    if (i < 0) srp::fail(SRP_E_NOT_FOUND, "object_id " + std::to_string(object_id) + " is not in the catalog");
    *out_index = i;
  });
}

SRP_API srp_status srp_catalog_object_info(const srp_catalog* catalog, int32_t index, srp_object_info* out) {
  return guarded("srp_catalog_object_info", [&] {
    const srp::ObjectModel& o = object_at(catalog, index);
    srp_object_info info{};
    info.struct_size = sizeof(srp_object_info);
    info.id = o.id;
    info.name = o.name.c_str();
    info.mesh_path = o.mesh_path.c_str();
    info.unit_scale = o.unit_scale;
    info.symmetry = static_cast<srp_symmetry>(o.symmetry);
    for (int k = 0; k < 3; ++k) {
      info.symmetry_axis[k] = o.symmetry_axis[k];
      info.symmetry_axis_point[k] = o.symmetry_axis_point[k];
      info.bbox_min[k] = o.bbox.min()[k];
      info.bbox_max[k] = o.bbox.max()[k];
    }
    info.num_symmetries = int32_t(o.symmetries.size());
    info.support = static_cast<srp_support>(o.support);
    info.num_vertices = int32_t(o.mesh.num_vertices());
    info.num_triangles = int32_t(o.mesh.num_triangles());
    info.diameter = o.diameter;
    info.num_grasps = int32_t(o.grasps.size());
    info.has_proximity_region = o.proximity ? 1 : 0;
    info.num_lods = int32_t(o.lods.size());
    srp::capi::write_versioned(out, info, "out");
  });
}

SRP_API srp_status srp_catalog_grasp(const srp_catalog* catalog, int32_t index, int32_t grasp_index, srp_pose* out) {
  return guarded("srp_catalog_grasp", [&] {
    require_not_null(out, "out");
    const srp::ObjectModel& o = object_at(catalog, index);
    const auto n = int32_t(o.grasps.size());
    if (grasp_index < 0 || grasp_index >= n)
      srp::fail(SRP_E_INVALID_ARG, "grasp_index " + std::to_string(grasp_index) + " is outside 0.." +
                                       std::to_string(n - 1) + " for object " + std::to_string(o.id));
    *out = srp::pose_to_c(o.grasps[size_t(grasp_index)]);
  });
}

SRP_API srp_status srp_catalog_symmetry(const srp_catalog* catalog, int32_t index, int32_t symmetry_index,
                                        srp_pose* out) {
  return guarded("srp_catalog_symmetry", [&] {
    require_not_null(out, "out");
    const srp::ObjectModel& o = object_at(catalog, index);
    const auto n = int32_t(o.symmetries.size());
    if (symmetry_index < 0 || symmetry_index >= n)
      srp::fail(SRP_E_INVALID_ARG, "symmetry_index " + std::to_string(symmetry_index) + " is outside 0.." +
                                       std::to_string(n - 1) + " for object " + std::to_string(o.id));
    *out = srp::pose_to_c(o.symmetries[size_t(symmetry_index)]);
  });
}

}  // extern "C"
