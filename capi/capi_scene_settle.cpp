// srp_scene_settle: an estimated scene made physically consistent for manipulation (known objects
// hidden under others put there, nothing floating).
#include "capi/guard.hpp"
#include "capi/handles.hpp"
#include "perceive/scene_consistency.hpp"

#include <memory>
#include <string>
#include <vector>

using srp::capi::guarded;
using srp::capi::require_not_null;

extern "C" {

SRP_API srp_status srp_scene_settle(const srp_catalog* catalog, const srp_scene* scene, const int32_t* known_ids,
                                    size_t num_known, srp_scene** out) {
  if (out) *out = nullptr;
  return guarded("srp_scene_settle", [&] {
    require_not_null(catalog, "catalog");
    require_not_null(scene, "scene");
    require_not_null(out, "out");
    if (num_known > 0) require_not_null(known_ids, "known_ids");
    if (num_known > 100000)
      srp::fail(SRP_E_INVALID_ARG, "num_known " + std::to_string(num_known) + " is over 100000");
    if (!scene->scene.camera_from_table)
      srp::fail(SRP_E_INVALID_ARG, "scene: no camera_from_table (the table is needed to tell what rests on what)");
    std::vector<int> ids;
    for (size_t i = 0; i < num_known; ++i) {
      if (!catalog->catalog.find(known_ids[i]))
        srp::fail(SRP_E_NOT_FOUND, "known_ids[" + std::to_string(i) + "] = " + std::to_string(known_ids[i]) +
                                       " is not in the catalog");
      ids.push_back(known_ids[i]);
    }
    for (size_t i = 0; i < scene->scene.objects.size(); ++i)
      if (!catalog->catalog.find(scene->scene.objects[i].object_id))
        srp::fail(SRP_E_NOT_FOUND, "scene object " + std::to_string(i) + " (id " +
                                       std::to_string(scene->scene.objects[i].object_id) + ") is not in the catalog");
    auto handle = std::make_unique<srp_scene>();
    handle->scene = srp::rest_on_supports(catalog->catalog, srp::explain_hidden_objects(catalog->catalog, scene->scene, ids));
    *out = handle.release();
  });
}

}  // extern "C"
