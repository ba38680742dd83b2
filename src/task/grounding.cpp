// Reachability-driven grounding (see grounding.hpp). Objects and predicates are interned as ints;
// the reachable facts are kept per predicate as tuples; each action schema is instantiated by a
// backtracking join over its preconditions in a greedy "most arguments already bound" order.
#include "task/grounding.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace srp::task {

std::string GroundTask::action_name(const GroundAction& a) const {
  std::string s = "(" + domain->actions[size_t(a.schema)].name;
  for (int o : a.args) s += " " + objects[size_t(o)];
  return s + ")";
}

int GroundTask::find_fact(const Atom& atom) const {
  for (size_t i = 0; i < facts.size(); ++i)
    if (facts[i] == atom) return int(i);
  return -1;
}

namespace {

struct VecHash {
  size_t operator()(const std::vector<int>& v) const noexcept {
    size_t h = 1469598103934665603ull;
    for (int x : v) h = (h ^ size_t(uint32_t(x))) * 1099511628211ull;
    return h;
  }
};

struct Term {
  bool is_param = false;
  int index = 0;  // parameter index or object index
};
struct LiftedAtom {
  int pred = 0;
  std::vector<Term> terms;
};
struct PreparedSchema {
  std::vector<LiftedAtom> pre;       // join order
  std::vector<LiftedAtom> neg;       // negative preconditions
  std::vector<std::pair<Term, Term>> equal, not_equal;
  std::vector<LiftedAtom> add, del;
  std::vector<std::vector<char>> allowed;  // [param][object]: object has the parameter's type
  size_t num_params = 0;
};

class Grounder {
 public:
  Grounder(const Domain& d, const Problem& p, const Deadline* deadline) : domain_(d), deadline_(deadline) {
    for (const auto& o : p.objects) add_object(o);
    for (const auto& c : d.constants)
      if (!object_index_.count(c.name)) add_object(c);
    for (size_t i = 0; i < d.predicates.size(); ++i) pred_index_[d.predicates[i].name] = int(i);
    reachable_.resize(d.predicates.size());
    for (const auto& a : d.actions)
      for (const auto& e : a.add_effects) fluent_.insert(pred_index_.at(e.predicate));
    for (const auto& a : d.actions)
      for (const auto& e : a.del_effects) fluent_.insert(pred_index_.at(e.predicate));
    for (const auto& a : p.init) add_fact(intern(a));
    for (const auto& a : d.actions) schemas_.push_back(prepare(a));
  }

  GroundResult run(const Problem& p, size_t max_actions) {
    std::vector<std::vector<int>> found;  // (schema, args...)
    bool changed = true;
    while (changed) {
      changed = false;
      for (size_t s = 0; s < schemas_.size(); ++s) {
        std::vector<int> binding(schemas_[s].num_params, -1);
        enumerate(int(s), 0, binding, [&](const std::vector<int>& args) {
          if (!admissible(schemas_[s], args)) return;
          std::vector<int> key{int(s)};
          key.insert(key.end(), args.begin(), args.end());
          if (!seen_actions_.insert(key).second) return;
          if (seen_actions_.size() > max_actions)
            fail(SRP_E_NO_SOLUTION, "grounding made more than " + std::to_string(max_actions) +
                                        " actions (max_ground_actions); the domain or problem is too large");
          found.push_back(key);
          for (const auto& e : schemas_[s].add) pending_.push_back(instantiate(e, args));
          changed = true;
        });
        for (auto& f : pending_) add_fact(std::move(f));
        pending_.clear();
      }
    }
    return finish(p, found);
  }

 private:
  void add_object(const TypedName& o) {
    object_index_[o.name] = int(objects_.size());
    objects_.push_back(o.name);
    object_types_.push_back(o.type);
  }
  std::vector<int> intern(const Atom& a) const {
    std::vector<int> t{pred_index_.at(a.predicate)};
    for (const auto& x : a.args) t.push_back(object_index_.at(x));
    return t;
  }
  void add_fact(std::vector<int> t) {
    if (!facts_.insert(t).second) return;
    reachable_[size_t(t[0])].emplace_back(t.begin() + 1, t.end());
  }
  PreparedSchema prepare(const ActionSchema& a) const {
    PreparedSchema ps;
    ps.num_params = a.params.size();
    std::map<std::string, int> param_index;
    for (size_t i = 0; i < a.params.size(); ++i) param_index[a.params[i].name] = int(i);
    auto lift = [&](const Atom& at) {
      LiftedAtom la;
      la.pred = pred_index_.at(at.predicate);
      for (const auto& x : at.args) {
        if (x[0] == '?') la.terms.push_back({true, param_index.at(x)});
        else la.terms.push_back({false, object_index_.at(x)});
      }
      return la;
    };
    const auto term = [&](const std::string& x) {
      return x[0] == '?' ? Term{true, param_index.at(x)} : Term{false, object_index_.at(x)};
    };
    for (const auto& [x, y] : a.equal) ps.equal.emplace_back(term(x), term(y));
    for (const auto& [x, y] : a.not_equal) ps.not_equal.emplace_back(term(x), term(y));
    for (const auto& at : a.neg_preconditions) ps.neg.push_back(lift(at));
    std::vector<LiftedAtom> pre;
    for (const auto& at : a.preconditions) pre.push_back(lift(at));
    for (const auto& at : a.add_effects) ps.add.push_back(lift(at));
    for (const auto& at : a.del_effects) ps.del.push_back(lift(at));
    ps.allowed.assign(a.params.size(), std::vector<char>(objects_.size(), 0));
    for (size_t i = 0; i < a.params.size(); ++i)
      for (size_t o = 0; o < objects_.size(); ++o) ps.allowed[i][o] = domain_.is_subtype(object_types_[o], a.params[i].type);
    // Greedy join order: the atom with the most arguments bound by earlier atoms; statics first on ties
    // (they are fixed and usually selective), then the predicate with the fewest reachable tuples.
    std::vector<char> bound(a.params.size(), 0), used(pre.size(), 0);
    for (size_t k = 0; k < pre.size(); ++k) {
      int best = -1;
      long best_score = 0;
      for (size_t j = 0; j < pre.size(); ++j) {
        if (used[j]) continue;
        long nb = 0, nu = 0;
        for (const auto& t : pre[j].terms) (t.is_param && !bound[size_t(t.index)] ? nu : nb)++;
        const long score = nb * 1000000 - nu * 100000 + (fluent_.count(pre[j].pred) ? 0 : 50000) -
                           long(std::min<size_t>(reachable_[size_t(pre[j].pred)].size(), 49999));
        if (best < 0 || score > best_score) {
          best = int(j);
          best_score = score;
        }
      }
      used[size_t(best)] = 1;
      for (const auto& t : pre[size_t(best)].terms)
        if (t.is_param) bound[size_t(t.index)] = 1;
      ps.pre.push_back(pre[size_t(best)]);
    }
    return ps;
  }
  // Equality and the negative preconditions on static predicates (fixed by the initial state).
  bool admissible(const PreparedSchema& ps, const std::vector<int>& args) const {
    const auto value = [&](const Term& t) { return t.is_param ? args[size_t(t.index)] : t.index; };
    for (const auto& [a, b] : ps.equal)
      if (value(a) != value(b)) return false;
    for (const auto& [a, b] : ps.not_equal)
      if (value(a) == value(b)) return false;
    for (const auto& la : ps.neg)
      if (!fluent_.count(la.pred) && facts_.count(instantiate(la, args))) return false;
    return true;
  }
  std::vector<int> instantiate(const LiftedAtom& la, const std::vector<int>& args) const {
    std::vector<int> t{la.pred};
    for (const auto& term : la.terms) t.push_back(term.is_param ? args[size_t(term.index)] : term.index);
    return t;
  }
  template <class Emit>
  void enumerate(int s, size_t k, std::vector<int>& binding, Emit&& emit) {
    const PreparedSchema& ps = schemas_[size_t(s)];
    if (k == ps.pre.size()) {
      bind_free(ps, 0, binding, emit);
      return;
    }
    const LiftedAtom& la = ps.pre[k];
    const auto& tuples = reachable_[size_t(la.pred)];
    const size_t n = tuples.size();
    std::vector<int> newly;
    for (size_t i = 0; i < n; ++i) {
      check_clock();
      const std::vector<int>& tup = reachable_[size_t(la.pred)][i];
      bool ok = true;
      newly.clear();
      for (size_t a = 0; a < la.terms.size() && ok; ++a) {
        const Term& t = la.terms[a];
        if (!t.is_param) {
          ok = tup[a] == t.index;
        } else if (binding[size_t(t.index)] >= 0) {
          ok = binding[size_t(t.index)] == tup[a];
        } else if (!ps.allowed[size_t(t.index)][size_t(tup[a])]) {
          ok = false;
        } else {
          binding[size_t(t.index)] = tup[a];
          newly.push_back(t.index);
        }
      }
      if (ok) {
        const std::vector<int> undo = newly;
        enumerate(s, k + 1, binding, emit);
        for (int p : undo) binding[size_t(p)] = -1;
      } else {
        for (int p : newly) binding[size_t(p)] = -1;
      }
    }
  }
  void check_clock() {
    if ((++steps_ & 4095) == 0 && deadline_ && deadline_->passed())
      fail(SRP_E_TIMEOUT, "grounding ran past time_limit_s = " + std::to_string(deadline_->limit_s) + " s (" +
                              std::to_string(seen_actions_.size()) + " actions so far)");
  }
  // Parameters no precondition mentions range over every object of their type.
  template <class Emit>
  void bind_free(const PreparedSchema& ps, size_t p, std::vector<int>& binding, Emit&& emit) {
    if (p == ps.num_params) {
      emit(binding);
      return;
    }
    if (binding[p] >= 0) return bind_free(ps, p + 1, binding, emit);
    for (size_t o = 0; o < objects_.size(); ++o) {
      check_clock();
      if (!ps.allowed[p][o]) continue;
      binding[p] = int(o);
      bind_free(ps, p + 1, binding, emit);
    }
    binding[p] = -1;
  }

  GroundResult finish(const Problem& p, const std::vector<std::vector<int>>& found) {
    GroundResult r;
    GroundTask& t = r.task;
    t.domain = &domain_;
    t.objects = objects_;
    std::unordered_map<std::vector<int>, int, VecHash> fact_id;
    // Facts in a fixed order (predicate, then tuple) so that the same input grounds identically.
    std::vector<std::vector<int>> fluent_facts;
    for (const auto& f : facts_)
      if (fluent_.count(f[0])) fluent_facts.push_back(f);
    std::sort(fluent_facts.begin(), fluent_facts.end());
    for (const auto& f : fluent_facts) {
      fact_id.emplace(f, int(t.facts.size()));
      Atom a;
      a.predicate = domain_.predicates[size_t(f[0])].name;
      for (size_t i = 1; i < f.size(); ++i) a.args.push_back(objects_[size_t(f[i])]);
      t.facts.push_back(std::move(a));
    }
    std::vector<std::vector<int>> sorted = found;
    std::sort(sorted.begin(), sorted.end());
    for (const auto& key : sorted) {
      const PreparedSchema& ps = schemas_[size_t(key[0])];
      GroundAction ga;
      ga.schema = key[0];
      ga.args.assign(key.begin() + 1, key.end());
      for (const auto& la : ps.pre)
        if (fluent_.count(la.pred)) ga.pre.push_back(fact_id.at(instantiate(la, ga.args)));
      for (const auto& la : ps.neg) {
        if (!fluent_.count(la.pred)) continue;  // decided by admissible()
        auto it = fact_id.find(instantiate(la, ga.args));
        if (it != fact_id.end()) ga.pre_false.push_back(it->second);  // else never true
      }
      ga.cost = domain_.actions[size_t(key[0])].cost;
      for (const auto& la : ps.add) ga.add.push_back(fact_id.at(instantiate(la, ga.args)));
      for (const auto& la : ps.del) {
        auto it = fact_id.find(instantiate(la, ga.args));
        if (it != fact_id.end()) ga.del.push_back(it->second);
      }
      for (auto* v : {&ga.pre, &ga.pre_false, &ga.add, &ga.del}) {
        std::sort(v->begin(), v->end());
        v->erase(std::unique(v->begin(), v->end()), v->end());
      }
      // STRIPS semantics: delete first, then add — a fact both deleted and added stays true.
      ga.del.erase(std::remove_if(ga.del.begin(), ga.del.end(),
                                  [&](int f) { return std::binary_search(ga.add.begin(), ga.add.end(), f); }),
                   ga.del.end());
      t.actions.push_back(std::move(ga));
    }
    for (const auto& a : p.init) {
      const auto tup = intern(a);
      if (fluent_.count(tup[0])) t.init.push_back(fact_id.at(tup));
    }
    for (const auto& a : p.goal) {
      const auto tup = intern(a);
      if (!fluent_.count(tup[0])) {
        bool in_init = false;
        for (const auto& b : p.init) in_init = in_init || b == a;
        if (!in_init && r.unreachable_goal.empty()) r.unreachable_goal = to_string(a);
        continue;
      }
      auto it = fact_id.find(tup);
      if (it == fact_id.end()) {
        if (r.unreachable_goal.empty()) r.unreachable_goal = to_string(a);
        continue;
      }
      t.goal.push_back(it->second);
    }
    for (auto* v : {&t.init, &t.goal}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    return r;
  }

  const Domain& domain_;
  const Deadline* deadline_;
  size_t steps_ = 0;
  std::vector<std::string> objects_, object_types_;
  std::unordered_map<std::string, int> object_index_, pred_index_;
  std::set<int> fluent_;
  std::unordered_set<std::vector<int>, VecHash> facts_, seen_actions_;
  std::vector<std::vector<std::vector<int>>> reachable_;  // [pred] -> arg tuples
  std::vector<std::vector<int>> pending_;
  std::vector<PreparedSchema> schemas_;
};

}  // namespace

GroundResult ground(const Domain& domain, const Problem& problem, size_t max_actions, const Deadline* deadline) {
  validate_problem(domain, problem, "problem '" + problem.name + "'");
  Grounder g(domain, problem, deadline);
  return g.run(problem, max_actions);
}

}  // namespace srp::task
