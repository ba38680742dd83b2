// Structural check of a PLY file before it reaches assimp. The header must follow Paul Bourke's
// grammar (magic, one format line, comment / obj_info, element NAME COUNT, property TYPE NAME,
// property list COUNT_TYPE ITEM_TYPE NAME, end_header) and the body must hold what the header
// declares: every element instance present, list counts integers within their count type and
// within the file. Assimp 5.2's PLY reader loops forever on some malformed headers and allocates
// whatever a corrupt count asks for (both found by fuzz_mesh); a file that fails here gets an
// SRP_E_FORMAT error naming the file and the header line or element instance instead.
#pragma once

#include <string>

namespace srp {

// True when assimp would read the file as PLY: a .ply extension (any case) or a file that starts
// with "ply".
bool looks_like_ply(const std::string& path);

// Throws srp::Error(SRP_E_FORMAT) naming `path` and what is wrong (SRP_E_IO when unreadable).
// One pass over the file, no allocation per element.
void check_ply_file(const std::string& path);

}  // namespace srp
