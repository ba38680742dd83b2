// Physical consistency of an estimated scene, after DIGEST:
//  - nothing floats: rest_on_supports lowers each object that the scene graph finds unsupported
//    (an estimate a few millimetres to centimetres above what holds it) straight down until it
//    touches the table or an object below it, so that its relations and a grasp planned on it
//    are those of an object at rest;
//  - objects that a task knows are there but that no detection shows: "under" is a valid
//    explanation. A known object that the estimate lacks is put under an estimated object that
// stands raised above the table with nothing estimated below it, when the missing object is tall
// enough to hold it up there (a bowl hidden under the plate that rests on it): upright, on the
// table, centred below the raised object's box. Objects that nothing explains stay missing, and
// the notes say which and why.
#pragma once

#include "core/scene.hpp"
#include "model/catalog.hpp"

#include <string>
#include <vector>

namespace srp {

// `scene` needs camera_from_table (both functions). Returns the scene with the explained objects
// appended.
Scene explain_hidden_objects(const Catalog& catalog, const Scene& scene, const std::vector<int>& known_ids,
                             std::vector<std::string>* notes = nullptr);

// The scene with its unsupported objects lowered onto what is below them (lowest first; poses in
// the scene's camera frame, orientation unchanged). `notes` (optional) says what moved how far.
Scene rest_on_supports(const Catalog& catalog, const Scene& scene, std::vector<std::string>* notes = nullptr);

}  // namespace srp
