// BOP's symmetry annotation of models_info.json, read and written in one place: per object
// "symmetries_discrete" (row-major 4x4 object_from_object, translation in millimetres) and
// "symmetries_continuous" ([{"axis": [x, y, z], "offset": [x, y, z]}], the offset a point on the
// axis in millimetres). The BOP models loader, the dataset writer and `srp symmetries` /
// `srp eval --symmetries` (a file in the same format, keyed by object id, overriding what the
// dataset's models_info says) share it.
#pragma once

#include "model/catalog.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace srp {

// Sets the model's symmetry fields from one models_info entry (absent fields: none); errors are
// SRP_E_FORMAT naming `where` and the field.
void parse_bop_symmetries(const nlohmann::json& info, const std::string& where, ObjectModel& model);

// The model's symmetry fields as models_info writes them (an empty object for none).
nlohmann::json bop_symmetry_fields(const ObjectModel& model);

// A models_info-style file: its entries keyed by object id, in id order. SRP_E_NOT_FOUND / IO /
// FORMAT naming the file (malformed JSON, a key that is not a positive integer, a repeated id).
std::vector<std::pair<int, nlohmann::json>> read_models_info(const std::string& path);

// Replaces the symmetry annotation of each object the file lists (an entry without symmetry
// fields means none); an id the catalog lacks is SRP_E_INVALID_ARG naming it.
void apply_symmetry_file(const std::string& path, Catalog& catalog);
// Writes every object's symmetry fields, keyed by id (with its name).
void write_symmetry_file(const Catalog& catalog, const std::string& path);

}  // namespace srp
