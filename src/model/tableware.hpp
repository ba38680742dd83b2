// The built-in procedural tableware set: tray, plate, bowl, mug, cup, can, box, made by code (no
// downloaded assets) with sensible sizes, symmetries and grasps.
#pragma once

#include "model/catalog.hpp"

#include <string>

namespace srp {

// The set as objects with meshes (ids 1..7), ready to use without files.
Catalog make_tableware(const CatalogOptions& options = {});

// Writes one PLY per object plus catalog.json into `directory` (created if missing) and returns the
// path of catalog.json. Deterministic: the same bytes every time.
std::string write_tableware(const std::string& directory);

}  // namespace srp
