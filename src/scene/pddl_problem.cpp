// Scene graphs -> PDDL problem (see pddl_problem.hpp).
#include "scene/pddl_problem.hpp"

#include "core/error.hpp"
#include "scene/declared_goal.hpp"
#include "scene/proximity.hpp"

#include <algorithm>
#include <cctype>
#include <set>

namespace srp::scene {

std::string pddl_name(const std::string& name) {
  std::string s;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    s += std::isalnum(u) ? char(std::tolower(u)) : '-';
  }
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) s = "o-" + s;
  return s;
}

namespace {

using task::Atom;
using Kind = GoalRelation::Kind;

struct Names {
  std::map<int, std::string> of_id;
  std::set<std::string> used{"table"};
  const std::string& get(const Catalog& catalog, int id) {
    auto it = of_id.find(id);
    if (it != of_id.end()) return it->second;
    const ObjectModel* m = catalog.find(id);
    std::string n = pddl_name(m ? m->name : "obj-" + std::to_string(id));
    if (used.count(n) || n.rfind("v-", 0) == 0 || (n.size() > 1 && n[0] == 'n' && std::isdigit(n[1])))
      n += "-" + std::to_string(id);
    used.insert(n);
    return of_id[id] = n;
  }
};

// The goal's relations as catalog-id triples, from the goal graph plus the declared ones.
std::vector<GoalRelation> goal_relations(const SceneGraph* goal, const ProblemOptions& o) {
  std::vector<GoalRelation> out;
  if (goal) {
    for (const auto& e : goal->edges) {
      const GraphNode& from = goal->nodes[size_t(e.from)];
      const GraphNode& to = goal->nodes[size_t(e.to)];
      if (e.relation == Relation::On || e.relation == Relation::In) {
        if (to.kind == GraphNode::Kind::Table) {
          if (o.table_goals) out.push_back({Kind::OnTable, from.object_id, 0});
        } else {
          out.push_back({e.relation == Relation::On ? Kind::On : Kind::In, from.object_id, to.object_id});
        }
      } else if (e.relation == Relation::InRegion) {
        out.push_back({Kind::Near, to.object_id, goal->nodes[size_t(from.parent)].object_id});
      }
    }
  }
  for (const auto& r : o.extra_goals) out.push_back(r);
  return out;
}

void check_goal(const Catalog& catalog, const SceneGraph& init, const std::vector<GoalRelation>& goals) {
  std::set<int> present;
  for (const auto& n : init.nodes)
    if (n.kind == GraphNode::Kind::Object) present.insert(n.object_id);
  std::map<int, GoalRelation> support, near;  // child -> its support goal, its near goal
  for (const auto& r : goals) {
    for (int id : {r.child_id, r.parent_id}) {
      if (r.kind == Kind::OnTable && id == r.parent_id) continue;
      if (!catalog.find(id))
        fail(SRP_E_NOT_FOUND, "goal " + describe_goal(catalog, r) + ": object id " + std::to_string(id) + " is not in the catalog");
      if (!present.count(id))
        fail(SRP_E_NO_SOLUTION, "goal " + describe_goal(catalog, r) + ": " + catalog.find(id)->name + " (id " +
                                    std::to_string(id) + ") is not in the initial scene");
    }
    if (r.kind != Kind::OnTable && r.child_id == r.parent_id)
      fail(SRP_E_NO_SOLUTION, "goal " + describe_goal(catalog, r) + " relates an object to itself");
    if (r.kind == Kind::On && catalog.find(r.parent_id)->support != Support::On)
      fail(SRP_E_NO_SOLUTION, "goal " + describe_goal(catalog, r) + ": " + catalog.find(r.parent_id)->name +
                                  " does not support 'on' (catalog support type is not \"on\")");
    if (r.kind == Kind::In && catalog.find(r.parent_id)->support != Support::In)
      fail(SRP_E_NO_SOLUTION, "goal " + describe_goal(catalog, r) + ": " + catalog.find(r.parent_id)->name +
                                  " is not a container (catalog support type is not \"in\")");
    if (r.kind == Kind::Near) {
      // A child lies in one region at a time (default_domain.hpp).
      auto [it, fresh] = near.emplace(r.child_id, r);
      if (!fresh && it->second.parent_id != r.parent_id)
        fail(SRP_E_NO_SOLUTION, "goal asks for both " + describe_goal(catalog, it->second) + " and " + describe_goal(catalog, r) +
                                    " (an object lies near one parent)");
      continue;
    }
    auto [it, fresh] = support.emplace(r.child_id, r);
    if (!fresh && (it->second.kind != r.kind || it->second.parent_id != r.parent_id))
      fail(SRP_E_NO_SOLUTION, "goal asks for both " + describe_goal(catalog, it->second) + " and " + describe_goal(catalog, r));
  }
  // Near a parent it rests on or in, or near its own load: the region lies beside the parent.
  for (const auto& [child, r] : near)
    for (const auto& [a, b] : {std::pair<int, int>{child, r.parent_id}, std::pair<int, int>{r.parent_id, child}}) {
      auto it = support.find(a);
      if (it != support.end() && it->second.kind != Kind::OnTable && it->second.parent_id == b)
        fail(SRP_E_NO_SOLUTION, "goal asks for both " + describe_goal(catalog, it->second) + " and " + describe_goal(catalog, r) +
                                    " (near means beside, not on or in)");
    }
  // Two items on one convex supporter cannot both stand on it.
  std::map<int, int> on_count;
  for (const auto& [child, r] : support)
    if (r.kind == Kind::On && ++on_count[r.parent_id] > 1)
      fail(SRP_E_NO_SOLUTION, "goal puts two objects on " + catalog.find(r.parent_id)->name +
                                  " (a convex supporter holds one; use a container for several)");
  // Cycles in the support chains.
  for (const auto& [start, r0] : support) {
    std::string chain = catalog.find(start)->name;
    int cur = start;
    for (size_t steps = 0; steps <= support.size(); ++steps) {
      auto it = support.find(cur);
      if (it == support.end() || it->second.kind == Kind::OnTable) break;
      cur = it->second.parent_id;
      chain += std::string(it->second.kind == Kind::On ? " on " : " in ") + catalog.find(cur)->name;
      if (cur == start) fail(SRP_E_NO_SOLUTION, "goal support relations form a cycle: " + chain);
    }
  }
}

}  // namespace

RearrangeProblem make_rearrange_problem(const Catalog& catalog, const SceneGraph& init, const SceneGraph* goal,
                                        const ProblemOptions& options) {
  const std::vector<GoalRelation> goals = goal_relations(goal, options);
  check_goal(catalog, init, goals);
  RearrangeProblem out;
  task::Problem& p = out.problem;
  p.name = "srp-rearrange";
  p.domain_name = "srp-tabletop";
  Names names;
  std::vector<int> instance_ids;
  for (const auto& n : init.nodes)
    if (n.kind == GraphNode::Kind::Object) instance_ids.push_back(n.object_id);
  const int k = int(instance_ids.size());
  auto level = [](int i) { return "n" + std::to_string(i); };
  for (int id : instance_ids) {
    const std::string& nm = names.get(catalog, id);
    p.objects.push_back({nm, "item"});
    out.object_ids[nm] = id;
  }
  // One virtual region per goal near pair.
  struct Region {
    std::string name;
    int parent_id, child_id;
  };
  std::vector<Region> regions;
  for (const auto& r : goals)
    if (r.kind == Kind::Near) {
      Region reg{"v-" + names.get(catalog, r.parent_id) + "-" + names.get(catalog, r.child_id), r.parent_id, r.child_id};
      bool dup = false;
      for (const auto& q : regions) dup = dup || q.name == reg.name;
      if (!dup) regions.push_back(reg);
    }
  for (const auto& r : regions) p.objects.push_back({r.name, "virtual"});

  // Initial state.
  auto id_instance = [&](int id) {
    for (int i = 0; i < k; ++i)
      if (instance_ids[size_t(i)] == id) return i;
    return -1;
  };
  std::map<int, int> load, anchors;
  std::set<int> not_clear, in_region;
  for (int i = 0; i < k; ++i) {
    const int id = instance_ids[size_t(i)];
    const std::string& nm = names.get(catalog, id);
    const int s = init.supporter_of(init.node_of_instance(i));
    if (s <= 0) {
      p.init.push_back({"ontable", {nm}});
      if (s < 0) out.notes.push_back(nm + " is unsupported in the initial scene; planned as if on the table");
    } else {
      const GraphNode& sup = init.nodes[size_t(s)];
      const bool in = catalog.find(sup.object_id)->support == Support::In;
      p.init.push_back({in ? "in" : "on", {nm, names.get(catalog, sup.object_id)}});
      if (in) ++load[sup.object_id];
      else not_clear.insert(sup.object_id);
    }
  }
  for (const auto& r : regions) {
    const int pi = id_instance(r.parent_id), ci = id_instance(r.child_id);
    // An item lies in at most one region at a time (domain limitation, see default_domain.hpp).
    if (!in_region.count(r.child_id) && near_by_geometry(init.geometry, pi, ci, options.near)) {
      p.init.push_back({"in", {r.name, names.get(catalog, r.child_id)}});
      in_region.insert(r.child_id);
      ++anchors[r.parent_id];
    }
    p.init.push_back({"has", {names.get(catalog, r.parent_id), r.name}});
    p.init.push_back({"region-for", {r.name, names.get(catalog, r.child_id)}});
  }
  for (int id : instance_ids) {
    const std::string& nm = names.get(catalog, id);
    if (!not_clear.count(id)) p.init.push_back({"clear", {nm}});
    if (!in_region.count(id)) p.init.push_back({"loose", {nm}});
    p.init.push_back({"load", {nm, level(load[id])}});
    p.init.push_back({"anchors", {nm, level(anchors[id])}});
    const Support s = catalog.find(id)->support;
    if (s == Support::On) p.init.push_back({"can-on", {nm}});
    if (s == Support::In) p.init.push_back({"can-in", {nm}});
  }
  // Counter levels: a container never needs to hold more than its initial load plus the items the
  // goal puts into it (anything else can wait on the table, which has room for all), and a parent
  // anchors at most one child per region. Fewer levels ground to far fewer actions.
  std::map<int, int> needed, regions_of;
  for (const auto& r : goals)
    if (r.kind == Kind::In) ++needed[r.parent_id];
  for (const auto& r : regions) ++regions_of[r.parent_id];
  int levels = 1;
  for (int id : instance_ids) levels = std::max({levels, load[id] + needed[id], regions_of[id]});
  levels = std::min(levels, k);
  for (int i = 0; i <= levels; ++i) p.objects.push_back({level(i), "level"});
  p.init.push_back({"handempty", {}});
  p.init.push_back({"zero", {level(0)}});
  for (int i = 0; i < levels; ++i) p.init.push_back({"succ", {level(i), level(i + 1)}});

  // Goal.
  std::set<Atom> seen;
  for (const auto& r : goals) {
    Atom a;
    const std::string& child = names.get(catalog, r.child_id);
    switch (r.kind) {
      case Kind::OnTable: a = {"ontable", {child}}; break;
      case Kind::On: a = {"on", {child, names.get(catalog, r.parent_id)}}; break;
      case Kind::In: a = {"in", {child, names.get(catalog, r.parent_id)}}; break;
      case Kind::Near:
        a = {"in", {"v-" + names.get(catalog, r.parent_id) + "-" + child, child}};
        break;
    }
    if (seen.insert(a).second) p.goal.push_back(a);
  }
  return out;
}

}  // namespace srp::scene
