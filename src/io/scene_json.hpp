// Scene JSON, the tool's and the library's scene file:
// {
//   "catalog": "catalog.json",                  optional, relative to this file
//   "camera": {"fx":..,"fy":..,"cx":..,"cy":..,"width":640,"height":480},
//   "camera_from_table": {"p":[x,y,z], "q":[w,x,y,z]},   optional
//   "frame": "camera" | "table",                 frame of the object poses; "table" needs
//                                                camera_from_table; default "camera"
//   "objects": [{"id": 3, "pose": {"p":[..], "q":[w,x,y,z]}, "score": 0.9}, ...]
// }
// Metres, quaternions w first. Written with poses in the camera frame (plus camera_from_table).
#pragma once

#include "core/scene.hpp"

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace srp {

struct SceneFile {
  Scene scene;
  std::string catalog_path;  // resolved against the file's directory; empty if absent
};

// Throws srp::Error (SRP_E_NOT_FOUND, SRP_E_IO, SRP_E_FORMAT naming the file and field).
SceneFile read_scene_json(const std::string& path);
Scene scene_from_json(const nlohmann::json& j, const std::string& what);
nlohmann::json scene_to_json(const Scene& scene);
void write_scene_json(const Scene& scene, const std::string& path, const std::string& catalog_path = "");

nlohmann::json pose_to_json(const Pose& pose);
Pose pose_from_json(const nlohmann::json& j, const std::string& what);

}  // namespace srp
