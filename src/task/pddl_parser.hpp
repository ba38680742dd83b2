// Reads PDDL domains and problems: :requirements :strips :typing :negative-preconditions :equality
// :action-costs; :types (either-types in parameters), :constants, :predicates, :functions
// (total-cost) only; :action with :parameters, a precondition of atoms, (not atom), (= a b) and
// (not (= a b)), effects of atoms, (not atom) and (increase (total-cost) N) with a constant N;
// problems with :objects, :init (and (= (total-cost) 0)), a conjunctive positive :goal and
// (:metric minimize (total-cost)). Anything else (ADL, numeric fluents) is an SRP_E_FORMAT error
// with the line and column: "domain.pddl:12:5: unknown predicate 'onn' (declared: on, in, ...)".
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
