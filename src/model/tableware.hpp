// The built-in procedural tableware set: tray, plate, bowl, mug, cup, can, box, made by code (no
// downloaded assets) with sensible sizes, symmetries and grasps.
#pragma once

#include "model/catalog.hpp"

#include <string>

namespace srp {

// Object frames: origin at the centre of the bottom face, z up; metres; CCW outward, closed meshes
// with one colour per object. Open vessels have real wall thickness (outer and inner surfaces meet
// at the rim), so back-face culling draws them correctly.
//   id name   size (m)                 support symmetry                  grasps
//   1  tray   0.40 x 0.30 x 0.03        in      discrete: z half turn     4 rim pinches
//   2  plate  0.25 across, 0.02 high    on      continuous about z        4 rim pinches
//   3  bowl   0.16 across, 0.07 high    in      continuous about z        4 rim pinches
//   4  mug    0.08 body, 0.10 high      none    none (handle on +x)       handle, 3 rim, 1 side
//   5  cup    0.05 -> 0.07, 0.09 high   none    continuous about z        4 top, 4 side
//   6  can    0.066 across, 0.12 high   none    continuous about z        4 top, 4 side
//   7  box    0.16 x 0.10 x 0.06        on      discrete: x, y, z half    2 top, 2 side
//                                               turns about its centre
// Every object has a proximity region (cylinder or box standing on the table around it).

// The set as objects with meshes (ids 1..7), ready to use without files (mesh_path is empty).
Catalog make_tableware(const CatalogOptions& options = {});

// Writes one PLY per object plus catalog.json into `directory` (created if missing) and returns the
// path of catalog.json. Deterministic: the same bytes every time.
std::string write_tableware(const std::string& directory);

}  // namespace srp
