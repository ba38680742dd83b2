// Flags shared by `srp estimate` and `srp bench` (defined in estimate_args.cpp): the DIGEST options
// and a progress bar for terminals.
#pragma once

#include "cli/args.hpp"
#include "perceive/estimator.hpp"

#include <set>
#include <string>

namespace srp::cli {

// --mode 6dof|3dof|upright, --particles P, --iterations I, --seed S, --threads T, --budget SECONDS.
// `fallback_mode` when --mode is absent.
EstimateOptions estimate_options_from_args(const Args& args, PoseMode fallback_mode = PoseMode::SixDof);
// --config default|reference (reference_estimate_options, applied first), the search tuning flags
// and --renderer cpu|osmesa, --full-frame.
// Their help: estimate_option_docs (cli/help.hpp).
// A progress callback drawing "[#####.....]  50 %  label" on stderr when it is a terminal (and
// doing nothing otherwise); it never cancels.
std::function<bool(double)> terminal_progress(const std::string& label);
void end_terminal_progress();

}  // namespace srp::cli
