// Writes the lifted model back as PDDL text (STRIPS + typing) that pyperplan and Fast Downward
// read. parse_problem(write_problem(p)) == p and likewise for domains (round trip).
#pragma once

#include "task/strips.hpp"

#include <string>

namespace srp::task {

std::string write_domain(const Domain& domain);
std::string write_problem(const Problem& problem);
// Writes text to a file; SRP_E_IO naming the path.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace srp::task
