// The lifted STRIPS model that PDDL files describe: a domain (types, predicates, action schemas)
// and a problem (typed objects, an initial state, a conjunctive goal), with typing (either-types
// too), negative preconditions, equality and constant action costs; positive goals, add/delete
// effects, no other ADL. Grounding and search live elsewhere.
#pragma once

#include <string>
#include <vector>

namespace srp::task {

// An atom: predicate name plus arguments. In an action schema an argument starting with '?' is a
// parameter; otherwise it names an object or domain constant.
struct Atom {
  std::string predicate;
  std::vector<std::string> args;
  bool operator==(const Atom& o) const { return predicate == o.predicate && args == o.args; }
  bool operator!=(const Atom& o) const { return !(*this == o); }
  bool operator<(const Atom& o) const {
    return predicate != o.predicate ? predicate < o.predicate : args < o.args;
  }
};

struct TypedName {
  std::string name;
  std::string type = "object";  // a type name, or "(either a b)"
  bool operator==(const TypedName& o) const { return name == o.name && type == o.type; }
};

struct PredicateDecl {
  std::string name;
  std::vector<TypedName> params;
};

struct ActionSchema {
  std::string name;
  std::vector<TypedName> params;
  std::vector<Atom> preconditions;  // conjunction of positive atoms
  std::vector<Atom> neg_preconditions;  // (not atom): must be false
  std::vector<std::pair<std::string, std::string>> equal, not_equal;  // (= a b), (not (= a b))
  std::vector<Atom> add_effects;
  std::vector<Atom> del_effects;
  int cost = 1;  // (increase (total-cost) N); 1 without :action-costs
};

struct Domain {
  std::string name;
  std::vector<std::string> requirements;  // ":strips", ":typing"
  std::vector<TypedName> types;           // name - parent ("object" for roots)
  std::vector<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<ActionSchema> actions;
  bool action_costs = false;  // declares (total-cost): plans are judged by their summed cost

  const PredicateDecl* find_predicate(const std::string& n) const;
  const ActionSchema* find_action(const std::string& n) const;
  // True if `type` is `ancestor` or a subtype of it ("object" is everything's ancestor); an
  // either-type `ancestor` accepts a subtype of any member, an either-type `type` needs all members.
  bool is_subtype(const std::string& type, const std::string& ancestor) const;
  bool has_type(const std::string& type) const;
};

struct Problem {
  std::string name;
  std::string domain_name;
  std::vector<TypedName> objects;
  std::vector<Atom> init;
  std::vector<Atom> goal;  // conjunction
  bool minimize_cost = false;  // (:metric minimize (total-cost))

  bool operator==(const Problem& o) const {
    return name == o.name && domain_name == o.domain_name && objects == o.objects && init == o.init &&
           goal == o.goal;
  }
};

// Checks a problem against its domain: known object types, predicates, arities and argument
// types; duplicate objects. `what` names the source in errors (SRP_E_FORMAT).
void validate_problem(const Domain& domain, const Problem& problem, const std::string& what);

// "(on mug plate)"
std::string to_string(const Atom& atom);

}  // namespace srp::task
