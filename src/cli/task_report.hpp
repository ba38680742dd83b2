// What `srp tray-demo` and `srp run` write per task: a picture strip (goal | start | end, depth
// overlays from the head camera), one JSON report entry, and one printed line.
#pragma once

#include "execute/tray_tasks.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace srp::cli {

// Writes DIR/STEM.png and returns the task's report entry; prints the task's line.
nlohmann::json report_task(const execute::TrayTaskResult& result, const std::string& directory, const std::string& stem);

}  // namespace srp::cli
