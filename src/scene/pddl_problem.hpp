// The PDDL problem for a rearrangement: initial facts from the initial scene graph, the goal from the
// goal scene graph (the paper: the goal's relations must hold, not its exact poses), in the
// vocabulary of the built-in domain (task/default_domain.hpp).
//
// Goal semantics: every object of the goal scene keeps its support relation — on(x, y), in(x, c),
// and (with table_goals) on(x, table) — and every goal near pair (p, c) becomes (in v_p_c c) for a
// virtual region v_p_c that (has p v_p_c). Objects absent from the goal are free to stay or move.
// A goal naming an object that is not in the initial scene, a supporter of the wrong kind, an object
// with two supporters, or a cyclic stack is SRP_E_NO_SOLUTION with a message saying why.
#pragma once

#include "scene/scene_graph.hpp"
#include "task/strips.hpp"

#include <map>
#include <string>
#include <vector>

namespace srp::scene {

// A goal relation declared by the user on top of (or instead of) the goal scene's.
struct GoalRelation {
  enum class Kind { On, In, OnTable, Near } kind = Kind::On;
  int child_id = 0;   // catalog ids
  int parent_id = 0;  // the supporter / near-parent; ignored for OnTable
};

struct ProblemOptions {
  bool table_goals = true;  // a goal object on the table must end on the table
  NearRule near;            // how "near" is judged in the initial scene
  std::vector<GoalRelation> extra_goals;
};

struct RearrangeProblem {
  task::Problem problem;
  std::map<std::string, int> object_ids;  // PDDL item name -> catalog id
  std::vector<std::string> notes;
};

// `goal` may be nullptr (only extra_goals then). Names are the catalog names made PDDL-safe.
RearrangeProblem make_rearrange_problem(const Catalog& catalog, const SceneGraph& init, const SceneGraph* goal,
                                        const ProblemOptions& options);

// "Mug #2" -> "mug-2"; never empty, starts with a letter.
std::string pddl_name(const std::string& name);

}  // namespace srp::scene
