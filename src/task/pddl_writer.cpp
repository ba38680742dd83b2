// PDDL text out. Objects are grouped by type in declaration order so that the round trip keeps the
// order of the object list.
#include "task/pddl_writer.hpp"

#include "core/error.hpp"

#include <fstream>

namespace srp::task {
namespace {

// "a b - t c - u": consecutive names of one type share the "- t".
// Types are written for every run when any name is typed (so an untyped run before a typed one is
// not absorbed into it), and omitted when the whole list is of type object.
std::string typed(const std::vector<TypedName>& names, bool always_type) {
  for (const auto& n : names) always_type = always_type || n.type != "object";
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) {
    s += (i ? " " : "") + names[i].name;
    const bool last_of_run = i + 1 == names.size() || names[i + 1].type != names[i].type;
    if (last_of_run && always_type) s += " - " + names[i].type;
  }
  return s;
}

std::string conj(const std::vector<Atom>& atoms, const std::string& indent) {
  if (atoms.empty()) return "()";
  if (atoms.size() == 1) return to_string(atoms[0]);
  std::string s = "(and";
  for (const auto& a : atoms) s += "\n" + indent + "  " + to_string(a);
  return s + ")";
}

// The precondition: positive atoms, (not atom), (= a b), (not (= a b)).
std::string precondition(const ActionSchema& a) {
  std::vector<std::string> parts;
  for (const auto& x : a.preconditions) parts.push_back(to_string(x));
  for (const auto& x : a.neg_preconditions) parts.push_back("(not " + to_string(x) + ")");
  for (const auto& [x, y] : a.equal) parts.push_back("(= " + x + " " + y + ")");
  for (const auto& [x, y] : a.not_equal) parts.push_back("(not (= " + x + " " + y + "))");
  if (parts.empty()) return "()";
  if (parts.size() == 1) return parts[0];
  std::string s = "(and";
  for (const auto& p : parts) s += "\n      " + p;
  return s + ")";
}

}  // namespace

std::string write_domain(const Domain& d) {
  std::string s = "(define (domain " + d.name + ")\n";
  if (!d.requirements.empty()) {
    s += "  (:requirements";
    for (const auto& r : d.requirements) s += " " + r;
    s += ")\n";
  }
  if (!d.types.empty()) s += "  (:types " + typed(d.types, true) + ")\n";
  if (!d.constants.empty()) s += "  (:constants " + typed(d.constants, false) + ")\n";
  s += "  (:predicates";
  for (const auto& p : d.predicates) {
    s += "\n    (" + p.name;
    if (!p.params.empty()) s += " " + typed(p.params, false);
    s += ")";
  }
  s += ")\n";
  if (d.action_costs) s += "  (:functions (total-cost) - number)\n";
  for (const auto& a : d.actions) {
    s += "  (:action " + a.name + "\n    :parameters (" + typed(a.params, false) + ")\n";
    s += "    :precondition " + precondition(a) + "\n";
    s += "    :effect (and";
    for (const auto& e : a.add_effects) s += "\n      " + to_string(e);
    for (const auto& e : a.del_effects) s += "\n      (not " + to_string(e) + ")";
    if (d.action_costs && a.cost) s += "\n      (increase (total-cost) " + std::to_string(a.cost) + ")";
    s += "))\n";
  }
  return s + ")\n";
}

std::string write_problem(const Problem& p) {
  std::string s = "(define (problem " + p.name + ")\n";
  s += "  (:domain " + p.domain_name + ")\n";
  s += "  (:objects " + typed(p.objects, false) + ")\n";
  s += "  (:init";
  if (p.minimize_cost) s += "\n    (= (total-cost) 0)";
  for (const auto& a : p.init) s += "\n    " + to_string(a);
  s += ")\n";
  s += "  (:goal " + conj(p.goal, "  ") + ")";
  if (p.minimize_cost) s += "\n  (:metric minimize (total-cost))";
  s += ")\n";
  return s;
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) fail(SRP_E_IO, "could not open '" + path + "' for writing");
  out << text;
  out.close();
  if (!out) fail(SRP_E_IO, "could not write '" + path + "'");
}

}  // namespace srp::task
