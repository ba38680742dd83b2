// Scenes: hand-made, from JSON, and their queries and JSON out.
#include "capi/frame.hpp"
#include "capi/guard.hpp"
#include "capi/handles.hpp"
#include "io/scene_json.hpp"

#include <nlohmann/json.hpp>

#include <memory>

using srp::capi::guarded;
using srp::capi::require_not_null;

namespace srp::capi {

static const srp_scene& scene_ref(const srp_scene* scene) {
  require_not_null(scene, "scene");
  return *scene;
}

}  // namespace srp::capi

extern "C" {

SRP_API srp_status srp_scene_create(const srp_intrinsics* intrinsics, const srp_pose* camera_from_table,
                                    const srp_object_pose* objects, size_t count, srp_scene** out) {
  if (out) *out = nullptr;
  return guarded("srp_scene_create", [&] {
    require_not_null(out, "out");
    if (count > 0) require_not_null(objects, "objects");
    if (count > 100000) srp::fail(SRP_E_INVALID_ARG, "count " + std::to_string(count) + " is over 100000");
    auto handle = std::make_unique<srp_scene>();
    if (intrinsics) handle->scene.camera = srp::capi::camera_from_c(*intrinsics, "intrinsics");
    if (camera_from_table) handle->scene.camera_from_table = srp::pose_from_c(*camera_from_table, "camera_from_table");
    for (size_t i = 0; i < count; ++i) {
      const std::string what = "objects[" + std::to_string(i) + "]";
      srp::SceneObject o;
      o.object_id = objects[i].object_id;
      o.camera_from_object = srp::pose_from_c(objects[i].camera_from_object, what + ".camera_from_object");
      srp::capi::require_finite(objects[i].score, what + ".score");
      o.score = objects[i].score;
      handle->scene.objects.push_back(o);
    }
    *out = handle.release();
  });
}

SRP_API srp_status srp_scene_load_json(const char* path, srp_scene** out) {
  if (out) *out = nullptr;
  return guarded("srp_scene_load_json", [&] {
    require_not_null(out, "out");
    require_not_null(path, "path");
    auto handle = std::make_unique<srp_scene>();
    handle->scene = srp::read_scene_json(path).scene;
    *out = handle.release();
  });
}

SRP_API void srp_scene_destroy(srp_scene* scene) { delete scene; }

SRP_API srp_status srp_scene_count(const srp_scene* scene, int32_t* out_count) {
  return guarded("srp_scene_count", [&] {
    const srp_scene& s = srp::capi::scene_ref(scene);
    require_not_null(out_count, "out_count");
    *out_count = int32_t(s.scene.objects.size());
  });
}

SRP_API srp_status srp_scene_get(const srp_scene* scene, int32_t index, srp_object_pose* out) {
  return guarded("srp_scene_get", [&] {
    const srp_scene& s = srp::capi::scene_ref(scene);
    require_not_null(out, "out");
    const auto n = int32_t(s.scene.objects.size());
    if (index < 0 || index >= n)
      srp::fail(SRP_E_INVALID_ARG, "index " + std::to_string(index) + " is outside 0.." + std::to_string(n - 1));
    const srp::SceneObject& o = s.scene.objects[size_t(index)];
    out->object_id = o.object_id;
    out->camera_from_object = srp::pose_to_c(o.camera_from_object);
    out->score = o.score;
  });
}

SRP_API srp_status srp_scene_camera_from_table(const srp_scene* scene, srp_pose* out) {
  return guarded("srp_scene_camera_from_table", [&] {
    const srp_scene& s = srp::capi::scene_ref(scene);
    require_not_null(out, "out");
    if (!s.scene.camera_from_table) srp::fail(SRP_E_NOT_FOUND, "the scene has no camera_from_table");
    *out = srp::pose_to_c(*s.scene.camera_from_table);
  });
}

SRP_API srp_status srp_scene_intrinsics(const srp_scene* scene, srp_intrinsics* out) {
  return guarded("srp_scene_intrinsics", [&] {
    const srp_scene& s = srp::capi::scene_ref(scene);
    require_not_null(out, "out");
    const srp::Camera& c = s.scene.camera;
    *out = srp_intrinsics{c.fx, c.fy, c.cx, c.cy, c.width, c.height};
  });
}

SRP_API srp_status srp_scene_to_json(const srp_scene* scene, char* buf, size_t capacity, size_t* needed) {
  return guarded("srp_scene_to_json", [&] {
    const srp_scene& s = srp::capi::scene_ref(scene);
    srp::capi::copy_out_string(srp::scene_to_json(s.scene).dump(2), buf, capacity, needed, "scene JSON");
  });
}

SRP_API srp_status srp_scene_save_json(const srp_scene* scene, const char* path) {
  return guarded("srp_scene_save_json", [&] {
    const srp_scene& s = srp::capi::scene_ref(scene);
    require_not_null(path, "path");
    srp::write_scene_json(s.scene, path);
  });
}

}  // extern "C"
