// An independent replay of rearrangement plans (shared by the planner tests and bench_plan), in the
// physical semantics written here rather than the PDDL: who stands on / lies in what, what is held,
// which child lies in which parent's region. It checks each action's preconditions and that the goal
// relations hold at the end.
#pragma once

#include "scene/rearrange.hpp"

#include <map>
#include <string>
#include <vector>

namespace srp::test {

using scene::GoalRelation;
using scene::GraphNode;
using scene::PlanStep;
using scene::SceneGraph;

struct World {
  const Catalog& catalog;
  std::map<int, int> support;            // id -> supporter id (0 = table), absent while held
  int held = -1;
  std::map<int, int> near_parent;        // child id -> parent id whose region it lies in
  std::string error;

  bool carries(int id) const {  // anything on, in or near it
    for (const auto& [c, s] : support)
      if (s == id) return true;
    for (const auto& [c, p] : near_parent)
      if (p == id) return true;
    return false;
  }
  bool step(const PlanStep& s) {
    const int x = s.arg_object_ids.at(0);
    auto bad = [&](const std::string& why) {
      error = s.action + " " + std::to_string(x) + ": " + why;
      return false;
    };
    if (s.action.rfind("pick", 0) == 0) {
      if (held >= 0) return bad("hand not empty");
      if (!support.count(x)) return bad("not on anything");
      if (carries(x)) return bad("something is on, in or near it");
      const bool near = s.action.find("-near") != std::string::npos;
      if (near != (near_parent.count(x) > 0)) return bad("region variant mismatch");
      const int from = support[x];
      if (s.action.rfind("pick-from-table", 0) == 0 && from != 0) return bad("not on the table");
      if ((s.action.rfind("pick-from-on", 0) == 0 || s.action.rfind("pick-from-in", 0) == 0) &&
          s.arg_object_ids.at(1) != from)
        return bad("not on/in the named supporter");
      support.erase(x);
      near_parent.erase(x);
      held = x;
      return true;
    }
    if (held != x) return bad("not holding it");
    int to = 0;
    if (s.action == "place-on" || s.action == "place-near-on") {
      to = s.arg_object_ids.at(1);
      if (catalog.find(to)->support != Support::On) return bad("supporter is not convex");
      for (const auto& [c, sup] : support)
        if (sup == to) return bad("supporter is occupied");
    } else if (s.action == "place-in" || s.action == "place-near-in") {
      to = s.arg_object_ids.at(1);
      if (catalog.find(to)->support != Support::In) return bad("not a container");
    } else if (s.action != "place-on-table" && s.action != "place-near-on-table") {
      return bad("unknown action");
    }
    if (to != 0 && !support.count(to)) return bad("target is held");
    if (s.action.find("-near") != std::string::npos) {
      int parent = -1;
      for (size_t k = 1; k < s.arg_object_ids.size(); ++k)
        if (s.args[k].rfind("v-", 0) == 0) parent = s.arg_object_ids.at(k + 1);  // (?v ?p) follow each other
      if (parent <= 0 || !support.count(parent)) return bad("near parent missing or held");
      near_parent[x] = parent;
    }
    support[x] = to;
    held = -1;
    return true;
  }
};

inline World world_of(const Catalog& c, const SceneGraph& g) {
  World w{c};
  for (const auto& n : g.nodes)
    if (n.kind == GraphNode::Kind::Object) {
      const int s = g.supporter_of(int(&n - &g.nodes[0]));
      w.support[n.object_id] = s <= 0 ? 0 : g.nodes[size_t(s)].object_id;
    }
  return w;
}

// "" when the plan replays and reaches every goal relation; else what went wrong first.
inline std::string replay_error(const Catalog& c, const scene::RearrangePlan& plan, const std::vector<GoalRelation>& goals) {
  World w = world_of(c, plan.init_graph);
  // Initial near facts come from the problem (the same geometric rule the planner saw).
  for (const auto& a : plan.problem.problem.init)
    if (a.predicate == "in" && a.args[0].rfind("v-", 0) == 0)
      for (const auto& b : plan.problem.problem.init)
        if (b.predicate == "has" && b.args[1] == a.args[0])
          w.near_parent[plan.problem.object_ids.at(a.args[1])] = plan.problem.object_ids.at(b.args[0]);
  for (size_t i = 0; i < plan.steps.size(); ++i)
    if (!w.step(plan.steps[i])) return "step " + std::to_string(i) + ": " + w.error;
  if (w.held != -1) return "the plan ends holding " + std::to_string(w.held);
  for (const auto& r : goals) {
    const std::string id = std::to_string(r.child_id);
    const auto s = w.support.find(r.child_id);
    switch (r.kind) {
      case GoalRelation::Kind::OnTable:
        if (s == w.support.end() || s->second != 0) return "goal: " + id + " is not on the table";
        break;
      case GoalRelation::Kind::On:
      case GoalRelation::Kind::In:
        if (s == w.support.end() || s->second != r.parent_id)
          return "goal: " + id + " is not on/in " + std::to_string(r.parent_id);
        break;
      case GoalRelation::Kind::Near: {
        const auto p = w.near_parent.find(r.child_id);
        if (p == w.near_parent.end() || p->second != r.parent_id)
          return "goal: " + id + " is not near " + std::to_string(r.parent_id);
        break;
      }
    }
  }
  return "";
}

}  // namespace srp::test
