// Where the srp tool finds libsrp's data files (the demo scene, the tray scenes, the robots): the
// folder SRP_DATA_FROM_BIN names relative to the tool's own directory, <prefix>/share/srp/data once
// installed (`cmake --install`) and build/share/srp/data (a link to the source's data/) in the build
// tree. No source or build path is compiled in, so an installed prefix can move.
#pragma once

#include <string>

namespace srp::cli {

// The data folder (not checked to exist).
std::string data_dir();
// data_dir()/relative; SRP_E_NOT_FOUND naming the path and the option that overrides it when the
// file is missing.
std::string data_file(const std::string& relative, const std::string& option);

}  // namespace srp::cli
