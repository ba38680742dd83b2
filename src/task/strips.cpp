// Queries on the lifted model and the problem-against-domain check.
#include "task/strips.hpp"

#include "core/error.hpp"

#include <map>

namespace srp::task {

const PredicateDecl* Domain::find_predicate(const std::string& n) const {
  for (const auto& p : predicates)
    if (p.name == n) return &p;
  return nullptr;
}

const ActionSchema* Domain::find_action(const std::string& n) const {
  for (const auto& a : actions)
    if (a.name == n) return &a;
  return nullptr;
}

namespace {

// "(either a b)" -> {a, b}; a plain type -> {type}.
std::vector<std::string> members(const std::string& type) {
  if (type.rfind("(either ", 0) != 0) return {type};
  std::vector<std::string> out;
  std::string cur;
  for (size_t i = 8; i < type.size(); ++i) {
    if (type[i] == ' ' || type[i] == ')') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += type[i];
    }
  }
  return out;
}

}  // namespace

bool Domain::has_type(const std::string& type) const {
  if (type.rfind("(either ", 0) == 0) {
    for (const auto& m : members(type))
      if (!has_type(m)) return false;
    return true;
  }
  if (type == "object") return true;
  for (const auto& t : types)
    if (t.name == type) return true;
  return false;
}

bool Domain::is_subtype(const std::string& type, const std::string& ancestor) const {
  if (ancestor == "object" || type == ancestor) return true;
  if (type.rfind("(either ", 0) == 0) {
    for (const auto& m : members(type))
      if (!is_subtype(m, ancestor)) return false;
    return true;
  }
  if (ancestor.rfind("(either ", 0) == 0) {
    for (const auto& m : members(ancestor))
      if (is_subtype(type, m)) return true;
    return false;
  }
  std::string t = type;
  // Walk up the parent chain; the bound guards against a cyclic hierarchy in a user file.
  for (size_t guard = 0; guard <= types.size(); ++guard) {
    const TypedName* decl = nullptr;
    for (const auto& d : types)
      if (d.name == t) decl = &d;
    if (!decl || decl->type == "object") return false;
    t = decl->type;
    if (t == ancestor) return true;
  }
  return false;
}

std::string to_string(const Atom& atom) {
  std::string s = "(" + atom.predicate;
  for (const auto& a : atom.args) s += " " + a;
  return s + ")";
}

void validate_problem(const Domain& domain, const Problem& problem, const std::string& what) {
  if (!problem.domain_name.empty() && !domain.name.empty() && problem.domain_name != domain.name)
    fail(SRP_E_FORMAT, what + ": problem is for domain '" + problem.domain_name + "', the domain is '" +
                           domain.name + "'");
  // Names -> types in a map: problems with 10 000 objects are checked in O(n log n).
  std::map<std::string, const std::string*> types;
  for (const auto& o : problem.objects) {
    if (!domain.has_type(o.type)) fail(SRP_E_FORMAT, what + ": object '" + o.name + "' has unknown type '" + o.type + "'");
    if (!types.emplace(o.name, &o.type).second) fail(SRP_E_FORMAT, what + ": object '" + o.name + "' is declared twice");
  }
  for (const auto& c : domain.constants) types.emplace(c.name, &c.type);
  auto type_of = [&](const std::string& obj) -> const std::string* {
    auto it = types.find(obj);
    return it == types.end() ? nullptr : it->second;
  };
  auto check_atom = [&](const Atom& a, const char* section) {
    const PredicateDecl* p = domain.find_predicate(a.predicate);
    if (!p) fail(SRP_E_FORMAT, what + ": " + section + ": unknown predicate '" + a.predicate + "' in " + to_string(a));
    if (p->params.size() != a.args.size())
      fail(SRP_E_FORMAT, what + ": " + section + ": " + to_string(a) + " has " + std::to_string(a.args.size()) +
                             " arguments, predicate '" + a.predicate + "' takes " + std::to_string(p->params.size()));
    for (size_t i = 0; i < a.args.size(); ++i) {
      const std::string* t = type_of(a.args[i]);
      if (!t) fail(SRP_E_FORMAT, what + ": " + section + ": unknown object '" + a.args[i] + "' in " + to_string(a));
      if (!domain.is_subtype(*t, p->params[i].type))
        fail(SRP_E_FORMAT, what + ": " + section + ": in " + to_string(a) + " argument '" + a.args[i] + "' is a " + *t +
                               ", expected a " + p->params[i].type);
    }
  };
  for (const auto& a : problem.init) check_atom(a, "init");
  for (const auto& a : problem.goal) check_atom(a, "goal");
}

}  // namespace srp::task
