// The opaque handles behind the C ABI's forward-declared structs.
#pragma once

#include "model/catalog.hpp"
#include "render/renderer.hpp"

#include <memory>
#include <mutex>

struct srp_catalog {
  srp::Catalog catalog;  // immutable after load
  // The OSMesa reference renderer for srp_render, made on first use. It caches this catalog's meshes
  // on the GPU side, so it lives and dies with the catalog. Guarded by osmesa_mutex.
  std::mutex osmesa_mutex;
  std::unique_ptr<srp::DepthRenderer> osmesa;
};

#include "core/scene.hpp"

struct srp_scene {
  srp::Scene scene;
};
