// What the search engines share (internal to search.cpp and search_lazy.cpp): the state store
// (states as bitsets in a flat arena, open-addressing hash index, parent links), the successor
// generator (each action is triggered by its rarest precondition fact, so a state only tests the
// actions whose trigger fact is true) and plan extraction.
#pragma once

#include "task/deadline.hpp"
#include "task/grounding.hpp"
#include "task/search.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace srp::task::detail {

inline bool holds(const uint64_t* s, int f) { return s[size_t(f) >> 6] >> (size_t(f) & 63) & 1; }

inline bool holds_all(const uint64_t* s, const std::vector<int>& facts) {
  for (int f : facts)
    if (!holds(s, f)) return false;
  return true;
}

inline bool holds_none(const uint64_t* s, const std::vector<int>& facts) {
  for (int f : facts)
    if (holds(s, f)) return false;
  return true;
}

class StateStore {
 public:
  explicit StateStore(size_t words) : words_(words) { index_.assign(1 << 12, -1); }
  size_t size() const { return parent_.size(); }
  size_t words() const { return words_; }
  const uint64_t* state(int id) const { return &arena_[size_t(id) * words_]; }
  int parent(int id) const { return parent_[size_t(id)]; }
  int via(int id) const { return via_[size_t(id)]; }
  // Bytes held now, and what the next insertion may grow that to (a vector doubling).
  size_t bytes() const {
    return arena_.capacity() * 8 + index_.capacity() * 4 + (parent_.capacity() + via_.capacity()) * 4;
  }
  size_t bytes_after_insert() const {
    size_t b = bytes();
    if (arena_.size() + words_ > arena_.capacity()) b += std::max(arena_.capacity(), words_) * 8;
    if (parent_.size() == parent_.capacity()) b += std::max<size_t>(parent_.capacity(), 1) * 8;
    if ((parent_.size() + 1) * 2 >= index_.size()) b += index_.size() * 8;
    return b;
  }
  // Returns (id, inserted).
  std::pair<int, bool> insert(const uint64_t* s, int parent, int via) {
    if ((parent_.size() + 1) * 2 >= index_.size()) grow();
    size_t slot = hash(s) & (index_.size() - 1);
    while (index_[slot] >= 0) {
      if (std::equal(s, s + words_, state(index_[slot]))) return {index_[slot], false};
      slot = (slot + 1) & (index_.size() - 1);
    }
    const int id = int(parent_.size());
    index_[slot] = id;
    arena_.insert(arena_.end(), s, s + words_);
    parent_.push_back(parent);
    via_.push_back(via);
    return {id, true};
  }
  int find(const uint64_t* s) const {
    size_t slot = hash(s) & (index_.size() - 1);
    while (index_[slot] >= 0) {
      if (std::equal(s, s + words_, state(index_[slot]))) return index_[slot];
      slot = (slot + 1) & (index_.size() - 1);
    }
    return -1;
  }
  void relink(int id, int parent, int via) {
    parent_[size_t(id)] = parent;
    via_[size_t(id)] = via;
  }

 private:
  size_t hash(const uint64_t* s) const {
    uint64_t h = 0x9e3779b97f4a7c15ull;
    for (size_t i = 0; i < words_; ++i) {
      h ^= s[i] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdull;
    }
    return size_t(h ^ (h >> 33));
  }
  void grow() {
    std::vector<int> bigger(index_.size() * 2, -1);
    for (size_t id = 0; id < parent_.size(); ++id) {
      size_t slot = hash(state(int(id))) & (bigger.size() - 1);
      while (bigger[slot] >= 0) slot = (slot + 1) & (bigger.size() - 1);
      bigger[slot] = int(id);
    }
    index_.swap(bigger);
  }
  size_t words_;
  std::vector<uint64_t> arena_;
  std::vector<int> index_, parent_, via_;
};

class Successors {
 public:
  explicit Successors(const GroundTask& t) : task_(t) {
    std::vector<int> uses(t.facts.size(), 0);
    for (const auto& a : t.actions)
      for (int f : a.pre) ++uses[size_t(f)];
    by_trigger_.resize(t.facts.size());
    for (size_t a = 0; a < t.actions.size(); ++a) {
      const auto& pre = t.actions[a].pre;
      if (pre.empty()) {
        always_.push_back(int(a));
        continue;
      }
      int best = pre[0];
      for (int f : pre)
        if (uses[size_t(f)] < uses[size_t(best)]) best = f;
      by_trigger_[size_t(best)].push_back(int(a));
    }
  }
  // Fills `out` (cleared) with the applicable actions, in increasing action index (determinism).
  void applicable(const uint64_t* s, std::vector<int>& out) const {
    out.clear();
    for (int a : always_)
      if (holds_none(s, task_.actions[size_t(a)].pre_false)) out.push_back(a);
    const size_t words = (task_.facts.size() + 63) / 64;
    for (size_t w = 0; w < words; ++w)
      for (uint64_t bits = s[w]; bits; bits &= bits - 1) {
        const size_t f = w * 64 + size_t(__builtin_ctzll(bits));
        for (int a : by_trigger_[f]) {
          const GroundAction& ga = task_.actions[size_t(a)];
          if (holds_all(s, ga.pre) && holds_none(s, ga.pre_false)) out.push_back(a);
        }
      }
    std::sort(out.begin(), out.end());
  }

 private:
  const GroundTask& task_;
  std::vector<std::vector<int>> by_trigger_;
  std::vector<int> always_;
};

inline void apply(const GroundAction& a, const uint64_t* from, uint64_t* to, size_t words) {
  std::copy(from, from + words, to);
  for (int f : a.del) to[size_t(f) >> 6] &= ~(uint64_t(1) << (size_t(f) & 63));
  for (int f : a.add) to[size_t(f) >> 6] |= uint64_t(1) << (size_t(f) & 63);
}

inline std::vector<int> extract(const StateStore& store, int id) {
  std::vector<int> plan;
  for (; store.parent(id) >= 0; id = store.parent(id)) plan.push_back(store.via(id));
  std::reverse(plan.begin(), plan.end());
  return plan;
}

inline std::vector<uint64_t> initial_state(const GroundTask& task, size_t words) {
  std::vector<uint64_t> s(words, 0);
  for (int f : task.init) s[size_t(f) >> 6] |= uint64_t(1) << (size_t(f) & 63);
  return s;
}

// One search's state space: the store, the successor generator, the initial state and a scratch
// state for successors.
struct Space {
  explicit Space(const GroundTask& task)
      : words(std::max<size_t>(1, (task.facts.size() + 63) / 64)), store(words), succ(task),
        init(initial_state(task, words)), next(words, 0) {}
  size_t words;
  StateStore store;
  Successors succ;
  std::vector<uint64_t> init, next;
};

// The limits of one search: options.max_nodes, max_state_bytes and the deadline.
struct Limits {
  const SearchOptions& options;
  Deadline deadline;
  bool out_of_time(size_t counter) const;  // checks the clock when counter % 16 == 0
  bool out_of_memory(size_t bytes) const;
  bool out_of_nodes(size_t stored) const;
};

long plan_cost(const GroundTask& task, const std::vector<int>& plan);

// LAMA-style lazy greedy best-first search with preferred operators, then plan improvement
// (search_lazy.cpp). Fills r's status, plan, counters and memory_bytes.
void lazy_search(const GroundTask& task, const Limits& limits, SearchResult& r);

}  // namespace srp::task::detail
