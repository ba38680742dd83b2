// Writes a synthetic BOP-layout dataset:
//   OUT/dataset_info.json           set name, seed, counts, generator settings
//   OUT/camera.json                 BOP dataset camera (intrinsics, depth_scale)
//   OUT/models/obj_XXXXXX.ply       meshes in millimetres, with vertex colours
//   OUT/models/models_info.json     diameter, min_*/size_* (mm), symmetries (BOP conventions)
//   OUT/test/SSSSSS/rgb/IIIIII.png, depth/IIIIII.png (uint16, mm, depth_scale 1)
//   OUT/test/SSSSSS/scene_camera.json (cam_K, depth_scale, width, height, cam_R_w2c/cam_t_w2c =
//                                      the camera-from-table pose)
//   OUT/test/SSSSSS/scene_gt.json, scene_gt_info.json
//   OUT/test/SSSSSS/scene_graph_gt.json  per image id, which instance is on/in which (format below)
//   OUT/test/SSSSSS/detections_gt.json   detections from GT (sim/gt_detections.hpp)
//
// scene_graph_gt.json: {"0": [{"inst": 0, "obj_id": 1, "relation": "on", "parent": "table"},
//                             {"inst": 1, "obj_id": 4, "relation": "in", "parent": 0, "parent_obj_id": 1}]}
// "inst" is the instance's index in scene_gt.json's list for that image; "parent" is an instance
// index or "table". The relations come from the physics' resting contacts (sim/scene_gen.hpp).
//
// Deterministic: the same catalog, spec and seed give byte-identical files. Every scene draws from
// its own random stream (Rng::derive(seed, scene)), so scene k does not depend on scenes < k.
#pragma once

#include "model/catalog.hpp"
#include "sim/gt_detections.hpp"
#include "sim/scene_gen.hpp"
#include "sim/sensor.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace srp::sim {

struct CameraSampling {
  Camera intrinsics;  // default: Kinect v1, 640x480, f = 525 px
  double min_distance = 1.0, max_distance = 1.6;              // metres to the table centre
  double min_elevation_deg = 30, max_elevation_deg = 70;      // above the table plane
  CameraSampling();
};

// camera_from_table for a camera on the hemisphere around the table centre, looking at it, with
// the table's z axis pointing up in the image.
Pose sample_camera_from_table(const CameraSampling& sampling, Rng& rng);

struct DatasetSpec {
  std::string name = "custom";
  int scenes = 1;
  int total_objects = 0;          // > 0: the counts per scene sum to this; 0: each scene draws
  int min_objects = 2, max_objects = 6;  // objects per scene (inclusive)
  SceneSpec scene;                // object_count is set per scene
  int images_per_scene = 1;
  CameraSampling camera;
  SensorOptions sensor;
  DetectionNoise detections;
};

struct DatasetSummary {
  int scenes = 0, images = 0, instances = 0;
  int attempts = 0, physics_steps = 0;  // summed over scenes
  double max_penetration = 0;           // metres, worst over the set (FCL)
  double seconds = 0;
};

// Per-scene object counts in [lo, hi] summing to `total` (or drawn uniformly when total == 0).
// Throws SRP_E_INVALID_ARG when no such split exists or lo < 1.
std::vector<int> allocate_counts(int scenes, int total, int lo, int hi, Rng& rng);

// Writes the whole dataset into `out_dir` (created). Throws srp::Error: SRP_E_INVALID_ARG for a
// catalog with fewer objects than max_objects or a count of zero, SRP_E_IO when a file cannot be
// written.
DatasetSummary write_dataset(const Catalog& catalog, const DatasetSpec& spec, uint64_t seed, const std::string& out_dir);

// models/ with obj_XXXXXX.ply (mm) and models_info.json.
void write_bop_models(const Catalog& catalog, const std::string& models_dir);

}  // namespace srp::sim
