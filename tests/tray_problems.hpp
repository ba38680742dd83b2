// Generated tray problems (shared by the planner tests and bench_plan): n objects — trays and bowls
// (containers), plates and boxes (convex supporters), the rest items — start partly in containers and
// on supporters; the goal puts items into containers and onto supporters, some plates and boxes into
// trays (so a support must be placed before what rests on it), and a few items near a parent.
#pragma once

#include "plan_fixtures.hpp"
#include "scene/pddl_problem.hpp"

#include <algorithm>
#include <map>
#include <random>
#include <vector>

namespace srp::test {

struct TrayProblem {
  Catalog catalog;
  Scene init;
  std::vector<scene::GoalRelation> goals;
};

inline TrayProblem make_tray_problem(int n, unsigned seed) {
  using Kind = scene::GoalRelation::Kind;
  TrayProblem p;
  std::mt19937 rng(seed);
  const int trays = std::max(1, n / 8), bowls = std::max(1, n / 10), plates = std::max(1, n / 6), boxes = n / 12;
  std::vector<int> tray_ids, bowl_ids, plate_ids, box_ids, item_ids;
  for (int i = 0; i < n; ++i) {
    const int id = i + 1;
    const std::string name = "o" + std::to_string(id);
    if (i < trays) {
      p.catalog.objects.push_back(make_model(id, name.c_str(), open_box_mesh(0.40f, 0.30f, 0.03f, 0.005f), Support::In));
      tray_ids.push_back(id);
    } else if (i < trays + bowls) {
      p.catalog.objects.push_back(make_model(id, name.c_str(), open_box_mesh(0.14f, 0.14f, 0.06f, 0.005f), Support::In));
      bowl_ids.push_back(id);
    } else if (i < trays + bowls + plates) {
      p.catalog.objects.push_back(make_model(id, name.c_str(), box_mesh(0.12f, 0.12f, 0.015f), Support::On));
      plate_ids.push_back(id);
    } else if (i < trays + bowls + plates + boxes) {
      p.catalog.objects.push_back(make_model(id, name.c_str(), box_mesh(0.10f, 0.08f, 0.04f), Support::On));
      box_ids.push_back(id);
    } else {
      p.catalog.objects.push_back(make_model(id, name.c_str(), box_mesh(0.04f, 0.04f, 0.06f), Support::None));
      item_ids.push_back(id);
    }
  }
  TableScene s(p.catalog);
  // Supporters in a row on the table, 0.5 m apart; items start in a tray (2 x 2 slots), in a bowl
  // (one), on a plate or box (one), or on the table in a second row.
  std::vector<int> supporters;
  for (const auto* v : {&tray_ids, &bowl_ids, &plate_ids, &box_ids}) supporters.insert(supporters.end(), v->begin(), v->end());
  std::map<int, double> x_of;
  for (size_t i = 0; i < supporters.size(); ++i) {
    x_of[supporters[i]] = 0.5 * double(i);
    s.add(supporters[i], x_of[supporters[i]], 0, 0);
  }
  std::map<int, int> used;  // supporter -> items placed in / on it initially
  for (size_t i = 0; i < item_ids.size(); ++i) {
    const int id = item_ids[i], sup = supporters[rng() % supporters.size()];
    const ObjectModel* m = p.catalog.find(sup);
    const bool tray = std::count(tray_ids.begin(), tray_ids.end(), sup) > 0;
    const int capacity = tray ? 4 : 1;
    if (rng() % 2 == 0 && used[sup] < capacity) {
      const int slot = used[sup]++;
      const double dx = tray ? (slot % 2 ? 0.1 : -0.1) : 0, dy = tray ? (slot / 2 ? 0.07 : -0.07) : 0;
      const double z = m->support == Support::In ? 0.005 : m->bbox.max().z();
      s.add(id, x_of[sup] + dx, dy, z);
    } else {
      s.add(id, 0.3 * double(i), 1.0, 0);
    }
  }
  p.init = s.scene;

  // Goals: a plate or box goes into a tray with probability 1/3; each item goes into a container
  // (1/2), onto a free convex supporter (1/4) or stays free; a free item near a parent (1/4).
  std::vector<int> free_convex;
  for (const auto* v : {&plate_ids, &box_ids})
    for (int id : *v) {
      free_convex.push_back(id);
      if (rng() % 3 == 0) p.goals.push_back({Kind::In, id, tray_ids[rng() % tray_ids.size()]});
    }
  std::vector<int> containers = tray_ids;
  containers.insert(containers.end(), bowl_ids.begin(), bowl_ids.end());
  std::shuffle(free_convex.begin(), free_convex.end(), rng);
  for (int id : item_ids) {
    const unsigned r = rng() % 4;
    if (r < 2) {
      p.goals.push_back({Kind::In, id, containers[rng() % containers.size()]});
    } else if (r == 2 && !free_convex.empty()) {
      p.goals.push_back({Kind::On, id, free_convex.back()});
      free_convex.pop_back();
    } else if (rng() % 2 == 0) {
      p.goals.push_back({Kind::Near, id, supporters[rng() % supporters.size()]});
    }
  }
  return p;
}

}  // namespace srp::test
