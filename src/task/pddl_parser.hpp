// Reads PDDL domains and problems in the STRIPS + typing subset: :requirements (:strips, :typing),
// :types, :constants, :predicates, :action with :parameters, a conjunction of positive atoms as
// :precondition, atoms and (not atom) as :effect; problems with :objects, :init, a conjunctive
// :goal. Anything else (either-types, ADL, numeric fluents) is an SRP_E_FORMAT error with the
// line and column: "domain.pddl:12:5: unknown predicate 'onn' (declared: on, in, ...)".
#pragma once

#include "task/strips.hpp"

#include <string>

namespace srp::task {

// `source` names the text in error messages (usually the file path).
Domain parse_domain(const std::string& text, const std::string& source);
// Checked against `domain`: object types, predicates, arity and argument types.
Problem parse_problem(const std::string& text, const std::string& source, const Domain& domain);

// A whole text file; SRP_E_NOT_FOUND / SRP_E_IO naming `what` and the path.
std::string read_text_file(const std::string& path, const char* what);

// Read a file (SRP_E_NOT_FOUND / SRP_E_IO) and parse it.
Domain load_domain_file(const std::string& path);
Problem load_problem_file(const std::string& path, const Domain& domain);

}  // namespace srp::task
