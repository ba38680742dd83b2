// PDDL domain/problem reader over the positioned s-expression tree (see pddl_parser.hpp).
#include "task/pddl_parser.hpp"

#include "core/error.hpp"
#include "task/pddl_sexpr.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace srp::task {
namespace {

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void error(const SExpr& at, const std::string& message) const {
    fail(SRP_E_FORMAT, where(source_, at) + message);
  }
  const std::string& name(const SExpr& e, const char* what) const {
    if (e.is_list) error(e, std::string("expected ") + what + ", found a list");
    return e.atom;
  }
  const SExpr& list(const SExpr& e, const char* what) const {
    if (!e.is_list) error(e, std::string("expected '(' to start ") + what + ", found '" + e.atom + "'");
    return e;
  }
  // "(keyword NAME)" as in (domain foo), (problem bar), (:domain foo)
  std::string header(const SExpr& e, const char* keyword) const {
    list(e, keyword);
    if (e.items.empty() || e.items[0].is_list || e.items[0].atom != keyword)
      error(e, std::string("expected (") + keyword + " NAME)");
    if (e.items.size() != 2) error(e, std::string("expected (") + keyword + " NAME) with one name");
    return name(e.items[1], "a name");
  }
  // a b - t c d - u e  →  [(a,t) (b,t) (c,u) (d,u) (e,object)]
  std::vector<TypedName> typed_list(const SExpr& e, size_t first, bool variables) const {
    std::vector<TypedName> out;
    size_t pending = 0;
    for (size_t i = first; i < e.items.size(); ++i) {
      const SExpr& it = e.items[i];
      if (it.is_list) error(it, "expected a name, found a list (either-types are not supported)");
      if (it.atom == "-") {
        if (i + 1 >= e.items.size()) error(it, "expected a type name after '-'");
        const SExpr& t = e.items[i + 1];
        if (pending == 0) error(it, "'-' with no names before it");
        const std::string type = t.is_list ? either(t) : t.atom;
        for (size_t k = out.size() - pending; k < out.size(); ++k) out[k].type = type;
        pending = 0;
        ++i;
        continue;
      }
      if (variables && it.atom[0] != '?') error(it, "expected a variable ?name, found '" + it.atom + "'");
      if (!variables && it.atom[0] == '?') error(it, "expected a name, found the variable '" + it.atom + "'");
      out.push_back({it.atom, "object"});
      ++pending;
    }
    return out;
  }
  // (either a b) -> "(either a b)"
  std::string either(const SExpr& t) const {
    if (t.items.size() < 2 || t.items[0].is_list || t.items[0].atom != "either")
      error(t, "expected a type name or (either TYPE ...) after '-'");
    std::string s = "(either";
    for (size_t k = 1; k < t.items.size(); ++k) s += " " + name(t.items[k], "a type name");
    return s + ")";
  }
  Atom atom(const SExpr& e) const {
    list(e, "an atom");
    if (e.items.empty()) error(e, "empty atom ()");
    Atom a;
    a.predicate = name(e.items[0], "a predicate name");
    if (a.predicate == "and" || a.predicate == "not" || a.predicate == "or" || a.predicate == "=" ||
        a.predicate == "forall" || a.predicate == "exists" || a.predicate == "when" || a.predicate == "imply")
      error(e, "'" + a.predicate + "' is not allowed here (positive atoms only)");
    for (size_t i = 1; i < e.items.size(); ++i) a.args.push_back(name(e.items[i], "an argument"));
    return a;
  }
  // () | atom | (and atom ...) ; `nodes` gets each atom's node for later checks
  std::vector<Atom> conjunction(const SExpr& e, std::vector<const SExpr*>* nodes) const {
    list(e, "a condition");
    std::vector<Atom> out;
    if (e.items.empty()) return out;
    if (!e.items[0].is_list && e.items[0].atom == "and") {
      for (size_t i = 1; i < e.items.size(); ++i) {
        const SExpr& c = e.items[i];
        if (c.is_list && !c.items.empty() && !c.items[0].is_list && c.items[0].atom == "not")
          error(c, "negative goals (not ...) are not supported");
        out.push_back(atom(c));
        if (nodes) nodes->push_back(&c);
      }
      return out;
    }
    out.push_back(atom(e));
    if (nodes) nodes->push_back(&e);
    return out;
  }

 private:
  std::string source_;
};

std::string declared_list(const Domain& d) {
  std::string s;
  for (const auto& p : d.predicates) s += (s.empty() ? "" : ", ") + p.name;
  return s;
}

const SExpr& expect_define(const Reader& r, const SExpr& root, const char* kind) {
  if (root.items.empty() || root.items[0].is_list || root.items[0].atom != "define")
    r.error(root, std::string("expected (define (") + kind + " NAME) ...)");
  if (root.items.size() < 2) r.error(root, std::string("expected (") + kind + " NAME) after define");
  return root;
}

// Checks an atom of an action schema: known predicate, arity, parameter or constant arguments with
// compatible types.
void check_schema_atom(const Reader& r, const Domain& d, const SExpr& node, const Atom& a,
                       const std::map<std::string, std::string>& params) {
  const PredicateDecl* p = d.find_predicate(a.predicate);
  if (!p) r.error(node, "unknown predicate '" + a.predicate + "' (declared: " + declared_list(d) + ")");
  if (p->params.size() != a.args.size())
    r.error(node, to_string(a) + " has " + std::to_string(a.args.size()) + " arguments, '" + a.predicate + "' takes " +
                      std::to_string(p->params.size()));
  for (size_t i = 0; i < a.args.size(); ++i) {
    std::string type;
    if (a.args[i][0] == '?') {
      auto it = params.find(a.args[i]);
      if (it == params.end()) r.error(node, "unknown parameter '" + a.args[i] + "' in " + to_string(a));
      type = it->second;
    } else {
      for (const auto& c : d.constants)
        if (c.name == a.args[i]) type = c.type;
      if (type.empty()) r.error(node, "unknown constant '" + a.args[i] + "' in " + to_string(a));
    }
    // A parameter may be of a subtype or a supertype of the predicate's (the grounder filters).
    if (!d.is_subtype(type, p->params[i].type) && !d.is_subtype(p->params[i].type, type))
      r.error(node, "in " + to_string(a) + " argument '" + a.args[i] + "' is a " + type + ", '" + a.predicate +
                        "' expects a " + p->params[i].type);
  }
}

bool is_keyword_list(const SExpr& e, const char* keyword) {
  return e.is_list && !e.items.empty() && !e.items[0].is_list && e.items[0].atom == keyword;
}

// An action's precondition: a conjunction of atoms, (not atom), (= a b) and (not (= a b)).
void parse_precondition(const Reader& r, const SExpr& v, ActionSchema& a, std::vector<std::pair<const SExpr*, Atom>>& to_check) {
  r.list(v, "a condition");
  std::vector<const SExpr*> items;
  if (is_keyword_list(v, "and")) {
    for (size_t i = 1; i < v.items.size(); ++i) items.push_back(&v.items[i]);
  } else if (!v.items.empty()) {
    items.push_back(&v);
  }
  for (const SExpr* c : items) {
    bool negated = false;
    const SExpr* at = c;
    if (is_keyword_list(*c, "not")) {
      if (c->items.size() != 2) r.error(*c, "expected (not ATOM)");
      negated = true;
      at = &c->items[1];
    }
    if (is_keyword_list(*at, "=")) {
      if (at->items.size() != 3) r.error(*at, "expected (= A B)");
      auto& list = negated ? a.not_equal : a.equal;
      list.emplace_back(r.name(at->items[1], "a parameter or constant"), r.name(at->items[2], "a parameter or constant"));
      continue;
    }
    if (at->is_list && !at->items.empty() && !at->items[0].is_list &&
        (at->items[0].atom == "or" || at->items[0].atom == "imply" || at->items[0].atom == "forall" ||
         at->items[0].atom == "exists" || at->items[0].atom == "not" || at->items[0].atom == "and"))
      r.error(*at, "'" + at->items[0].atom + "' is not supported in preconditions (a conjunction of literals)");
    Atom atom = r.atom(*at);
    (negated ? a.neg_preconditions : a.preconditions).push_back(atom);
    to_check.emplace_back(at, atom);
  }
}

// (increase (total-cost) N): the action's constant cost.
int parse_cost(const Reader& r, const Domain& d, const SExpr& e) {
  if (!d.action_costs) r.error(e, "(increase ...) needs (:functions (total-cost) - number) and :action-costs");
  if (e.items.size() != 3 || !is_keyword_list(e.items[1], "total-cost") || e.items[1].items.size() != 1)
    r.error(e, "expected (increase (total-cost) N)");
  const SExpr& n = e.items[2];
  if (n.is_list) r.error(n, "action costs must be constant non-negative integers (no numeric fluents)");
  if (n.atom.empty() || n.atom.size() > 9 || n.atom.find_first_not_of("0123456789") != std::string::npos)
    r.error(n, "expected a non-negative integer cost, found '" + n.atom + "'");
  return std::stoi(n.atom);
}

ActionSchema parse_action(const Reader& r, const Domain& d, const SExpr& e) {
  if (e.items.size() < 2) r.error(e, "expected (:action NAME ...)");
  ActionSchema a;
  a.name = r.name(e.items[1], "an action name");
  std::map<std::string, std::string> params;
  std::vector<std::pair<const SExpr*, Atom>> to_check;
  for (size_t i = 2; i < e.items.size(); i += 2) {
    const SExpr& key = e.items[i];
    const std::string& k = r.name(key, "an action keyword (:parameters, :precondition, :effect)");
    if (i + 1 >= e.items.size()) r.error(key, "expected a value after " + k);
    const SExpr& v = e.items[i + 1];
    if (k == ":parameters") {
      r.list(v, "the parameter list");
      a.params = r.typed_list(v, 0, true);
      for (const auto& p : a.params) {
        if (!d.has_type(p.type)) r.error(v, "parameter " + p.name + " has unknown type '" + p.type + "'");
        if (!params.emplace(p.name, p.type).second) r.error(v, "parameter " + p.name + " is declared twice");
      }
    } else if (k == ":precondition") {
      parse_precondition(r, v, a, to_check);
    } else if (k == ":effect") {
      r.list(v, "the effect");
      std::vector<const SExpr*> items;
      if (!v.items.empty() && !v.items[0].is_list && v.items[0].atom == "and") {
        for (size_t j = 1; j < v.items.size(); ++j) items.push_back(&v.items[j]);
      } else if (!v.items.empty()) {
        items.push_back(&v);
      }
      if (d.action_costs) a.cost = 0;  // an action without (increase ...) costs nothing
      for (const SExpr* it : items) {
        r.list(*it, "an effect");
        if (is_keyword_list(*it, "increase")) {
          a.cost = parse_cost(r, d, *it);
        } else if (!it->items.empty() && !it->items[0].is_list && it->items[0].atom == "not") {
          if (it->items.size() != 2) r.error(*it, "expected (not ATOM)");
          a.del_effects.push_back(r.atom(it->items[1]));
          to_check.emplace_back(&it->items[1], a.del_effects.back());
        } else {
          a.add_effects.push_back(r.atom(*it));
          to_check.emplace_back(it, a.add_effects.back());
        }
      }
    } else {
      r.error(key, "unsupported action keyword '" + k + "' (expected :parameters, :precondition or :effect)");
    }
  }
  for (const auto& [node, atom] : to_check) check_schema_atom(r, d, *node, atom, params);
  for (const auto* list : {&a.equal, &a.not_equal})
    for (const auto& [x, y] : *list)
      for (const std::string& arg : {x, y}) {
        bool known = arg[0] == '?' ? params.count(arg) > 0 : false;
        for (const auto& c : d.constants) known = known || c.name == arg;
        if (!known) r.error(e, "unknown parameter or constant '" + arg + "' in (= " + x + " " + y + ")");
      }
  return a;
}

}  // namespace

std::string read_text_file(const std::string& path, const char* what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(SRP_E_NOT_FOUND, std::string(what) + " '" + path + "' does not exist");
  if (std::filesystem::is_directory(path, ec)) fail(SRP_E_IO, std::string(what) + " '" + path + "' is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(SRP_E_IO, std::string(what) + " '" + path + "' could not be opened");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) fail(SRP_E_IO, std::string(what) + " '" + path + "' could not be read");
  return ss.str();
}

Domain parse_domain(const std::string& text, const std::string& source) {
  const Reader r(source);
  const SExpr root = parse_sexpr(text, source);
  expect_define(r, root, "domain");
  Domain d;
  d.name = r.header(root.items[1], "domain");
  std::set<std::string> seen;
  for (size_t i = 2; i < root.items.size(); ++i) {
    const SExpr& sec = r.list(root.items[i], "a domain section");
    if (sec.items.empty()) r.error(sec, "empty section ()");
    const std::string& key = r.name(sec.items[0], "a section keyword");
    if (key != ":action" && !seen.insert(key).second) r.error(sec, "section " + key + " appears twice");
    if (key == ":requirements") {
      for (size_t j = 1; j < sec.items.size(); ++j) {
        const std::string& q = r.name(sec.items[j], "a requirement");
        if (q != ":strips" && q != ":typing" && q != ":negative-preconditions" && q != ":equality" &&
            q != ":action-costs")
          r.error(sec.items[j], "requirement '" + q +
                                    "' is not supported (:strips, :typing, :negative-preconditions, :equality, :action-costs)");
        d.requirements.push_back(q);
      }
    } else if (key == ":types") {
      d.types = r.typed_list(sec, 1, false);
      for (const auto& t : d.types)
        if (t.name == "object") r.error(sec, "'object' is built in and cannot be declared");
      for (const auto& t : d.types)
        if (!d.has_type(t.type)) r.error(sec, "type '" + t.name + "' has unknown parent type '" + t.type + "'");
    } else if (key == ":constants") {
      d.constants = r.typed_list(sec, 1, false);
      for (const auto& c : d.constants)
        if (!d.has_type(c.type)) r.error(sec, "constant '" + c.name + "' has unknown type '" + c.type + "'");
    } else if (key == ":predicates") {
      for (size_t j = 1; j < sec.items.size(); ++j) {
        const SExpr& p = r.list(sec.items[j], "a predicate declaration");
        if (p.items.empty()) r.error(p, "empty predicate declaration ()");
        PredicateDecl decl;
        decl.name = r.name(p.items[0], "a predicate name");
        decl.params = r.typed_list(p, 1, true);
        for (const auto& a : decl.params)
          if (!d.has_type(a.type)) r.error(p, "predicate '" + decl.name + "' uses unknown type '" + a.type + "'");
        if (d.find_predicate(decl.name)) r.error(p, "predicate '" + decl.name + "' is declared twice");
        d.predicates.push_back(std::move(decl));
      }
    } else if (key == ":functions") {
      // Only the action-cost function: (total-cost) [- number].
      for (size_t j = 1; j < sec.items.size(); ++j) {
        const SExpr& f = sec.items[j];
        if (is_keyword_list(f, "total-cost") && f.items.size() == 1) {
          d.action_costs = true;
        } else if (f.is_list || (f.atom != "-" && f.atom != "number")) {
          r.error(f, "only (total-cost) - number is supported in :functions (no numeric fluents)");
        }
      }
    } else if (key == ":action") {
      ActionSchema a = parse_action(r, d, sec);
      if (d.find_action(a.name)) r.error(sec, "action '" + a.name + "' is declared twice");
      d.actions.push_back(std::move(a));
    } else {
      r.error(sec, "unsupported domain section '" + key + "'");
    }
  }
  if (d.actions.empty()) r.error(root, "domain '" + d.name + "' declares no actions");
  return d;
}

Problem parse_problem(const std::string& text, const std::string& source, const Domain& domain) {
  const Reader r(source);
  const SExpr root = parse_sexpr(text, source);
  expect_define(r, root, "problem");
  Problem p;
  p.name = r.header(root.items[1], "problem");
  std::map<std::string, std::string> types;
  for (const auto& c : domain.constants) types[c.name] = c.type;
  bool have_goal = false;
  auto check = [&](const SExpr& node, const Atom& a) {
    const PredicateDecl* decl = domain.find_predicate(a.predicate);
    if (!decl) r.error(node, "unknown predicate '" + a.predicate + "' (declared: " + declared_list(domain) + ")");
    if (decl->params.size() != a.args.size())
      r.error(node, to_string(a) + " has " + std::to_string(a.args.size()) + " arguments, '" + a.predicate +
                        "' takes " + std::to_string(decl->params.size()));
    for (size_t i = 0; i < a.args.size(); ++i) {
      auto it = types.find(a.args[i]);
      if (it == types.end()) r.error(node, "unknown object '" + a.args[i] + "' in " + to_string(a));
      if (!domain.is_subtype(it->second, decl->params[i].type))
        r.error(node, "in " + to_string(a) + " '" + a.args[i] + "' is a " + it->second + ", '" + a.predicate +
                          "' expects a " + decl->params[i].type);
    }
  };
  for (size_t i = 2; i < root.items.size(); ++i) {
    const SExpr& sec = r.list(root.items[i], "a problem section");
    if (sec.items.empty()) r.error(sec, "empty section ()");
    const std::string& key = r.name(sec.items[0], "a section keyword");
    if (key == ":domain") {
      if (sec.items.size() != 2) r.error(sec, "expected (:domain NAME)");
      p.domain_name = r.name(sec.items[1], "a domain name");
      if (!domain.name.empty() && p.domain_name != domain.name)
        r.error(sec, "problem is for domain '" + p.domain_name + "', the loaded domain is '" + domain.name + "'");
    } else if (key == ":objects") {
      p.objects = r.typed_list(sec, 1, false);
      for (const auto& o : p.objects) {
        if (!domain.has_type(o.type)) r.error(sec, "object '" + o.name + "' has unknown type '" + o.type + "'");
        if (!types.emplace(o.name, o.type).second) r.error(sec, "object '" + o.name + "' is declared twice");
      }
    } else if (key == ":init") {
      for (size_t j = 1; j < sec.items.size(); ++j) {
        const SExpr& f = sec.items[j];
        if (is_keyword_list(f, "=") && f.items.size() == 3 && is_keyword_list(f.items[1], "total-cost")) {
          if (f.items[2].is_list || f.items[2].atom != "0") r.error(f, "the initial total-cost must be 0");
          continue;
        }
        p.init.push_back(r.atom(sec.items[j]));
        check(sec.items[j], p.init.back());
      }
    } else if (key == ":goal") {
      if (sec.items.size() != 2) r.error(sec, "expected (:goal CONDITION)");
      std::vector<const SExpr*> nodes;
      p.goal = r.conjunction(sec.items[1], &nodes);
      for (size_t j = 0; j < nodes.size(); ++j) check(*nodes[j], p.goal[j]);
      have_goal = true;
    } else if (key == ":metric") {
      if (sec.items.size() != 3 || sec.items[1].is_list || sec.items[1].atom != "minimize" ||
          !is_keyword_list(sec.items[2], "total-cost"))
        r.error(sec, "only (:metric minimize (total-cost)) is supported");
      p.minimize_cost = true;
    } else if (key == ":requirements") {
      continue;  // the domain's decide
    } else {
      r.error(sec, "unsupported problem section '" + key + "'");
    }
  }
  if (!have_goal) r.error(root, "problem '" + p.name + "' has no (:goal ...)");
  return p;
}

Domain load_domain_file(const std::string& path) { return parse_domain(read_text_file(path, "PDDL domain file"), path); }

Problem load_problem_file(const std::string& path, const Domain& domain) {
  return parse_problem(read_text_file(path, "PDDL problem file"), path, domain);
}

}  // namespace srp::task
