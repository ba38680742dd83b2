// Goals declared as relations rather than shown as a goal scene: JSON such as
//   [{"on": ["mug", "plate"]}, {"in": ["cup", "tray"]}, {"near": ["can", "plate"]}, {"on_table": "bowl"}]
// (or {"goal": [...]}) and PDDL goal text such as
//   (:goal (and (on mug plate) (in cup tray) (near can plate) (ontable bowl)))
// "near": [child, parent] — the child lies in the parent's proximity region. Objects are catalog
// names (exact, case-insensitive, or as PDDL writes them: "Mug #2" = mug-2) or catalog ids.
// Consistency (objects in the start scene, no object in two places, no support cycles) is checked
// when the problem is made (pddl_problem.hpp).
#pragma once

#include "scene/pddl_problem.hpp"

#include <string>
#include <vector>

namespace srp::scene {

// SRP_E_FORMAT (malformed, with the JSON path or line:column), SRP_E_NOT_FOUND (an unknown object).
std::vector<GoalRelation> parse_goal_json(const std::string& text, const Catalog& catalog, const std::string& source);
std::vector<GoalRelation> parse_goal_pddl(const std::string& text, const Catalog& catalog, const std::string& source);

// JSON when the text starts with '[' or '{', else PDDL.
std::vector<GoalRelation> parse_goal_text(const std::string& text, const Catalog& catalog, const std::string& source);

// "on(mug (id 4), plate (id 2))"
std::string describe_goal(const Catalog& catalog, const GoalRelation& r);

}  // namespace srp::scene
