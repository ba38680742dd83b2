// Grounding: the lifted domain + problem become a propositional task (facts, actions with fact-index
// preconditions/add/delete lists). Only actions reachable from the initial state when deletes are
// ignored are made (a fixpoint over the preconditions, joined against the reachable facts), and
// static predicates (never in an effect) are evaluated away, so a 20-object problem grounds to a
// few thousand actions instead of the full cross product.
#pragma once

#include "task/deadline.hpp"
#include "task/strips.hpp"

#include <string>
#include <vector>

namespace srp::task {

struct GroundAction {
  int schema = 0;                 // index into Domain::actions
  std::vector<int> args;          // object indices (GroundTask::objects)
  std::vector<int> pre, add, del; // fact indices; sorted, del excludes facts that are also added
  std::vector<int> pre_false;     // fluent facts that must be false (negative preconditions); sorted
  int cost = 1;                   // :action-costs (total-cost increase); 1 without
};

struct GroundTask {
  std::vector<std::string> objects;  // problem objects then domain constants
  std::vector<Atom> facts;           // fluent facts
  std::vector<GroundAction> actions;
  std::vector<int> init;             // true fluent facts at the start, sorted
  std::vector<int> goal;             // fluent goal facts, sorted
  const Domain* domain = nullptr;    // the schemas (names, add effects) — must outlive the task

  std::string action_name(const GroundAction& a) const;  // "(pick-from-on mug plate n0)"
  int find_fact(const Atom& atom) const;                 // -1 if not a fluent fact
};

struct GroundResult {
  GroundTask task;
  // Empty if every goal atom is reachable ignoring deletes; else the first one that is not, e.g.
  // "(on mug plate)": no plan can exist (SRP_E_NO_SOLUTION at the caller).
  std::string unreachable_goal;
};

// Validates the problem against the domain first (SRP_E_FORMAT). `max_actions` guards against a
// user domain whose grounding explodes (SRP_E_NO_SOLUTION naming the limit); `deadline` (may be
// null) is checked inside the joins, SRP_E_TIMEOUT when it passes.
GroundResult ground(const Domain& domain, const Problem& problem, size_t max_actions = 2000000,
                    const Deadline* deadline = nullptr);

}  // namespace srp::task
