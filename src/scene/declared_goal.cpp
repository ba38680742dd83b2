// Declared goal relations from JSON or PDDL text (see declared_goal.hpp).
#include "scene/declared_goal.hpp"

#include "core/error.hpp"
#include "task/pddl_sexpr.hpp"

#include <nlohmann/json.hpp>

#include <cctype>

namespace srp::scene {
namespace {

using Kind = GoalRelation::Kind;

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A catalog id from a name (exact, case-insensitive or PDDL-safe) or a decimal id; `where` names the
// place in the input for errors.
int resolve(const Catalog& catalog, const std::string& token, const std::string& where) {
  if (!token.empty() && token.find_first_not_of("0123456789") == std::string::npos && token.size() < 10) {
    const int id = std::stoi(token);
    if (!catalog.find(id)) fail(SRP_E_NOT_FOUND, where + ": object id " + token + " is not in the catalog");
    return id;
  }
  for (const auto& o : catalog.objects)
    if (o.name == token) return o.id;
  for (const auto& o : catalog.objects)
    if (lower(o.name) == lower(token) || pddl_name(o.name) == lower(token)) return o.id;
  fail(SRP_E_NOT_FOUND, where + ": no catalog object is named '" + token + "'");
}

Kind kind_of(const std::string& key, bool* ok) {
  *ok = true;
  if (key == "on") return Kind::On;
  if (key == "in") return Kind::In;
  if (key == "near") return Kind::Near;
  if (key == "on_table" || key == "ontable") return Kind::OnTable;
  *ok = false;
  return Kind::On;
}

std::string json_token(const nlohmann::json& v, const std::string& where) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  fail(SRP_E_FORMAT, where + ": expected an object name or id, found " + v.dump());
}

GoalRelation json_relation(const nlohmann::json& item, const Catalog& catalog, const std::string& where) {
  if (!item.is_object() || item.size() != 1)
    fail(SRP_E_FORMAT, where + ": expected one relation such as {\"on\": [\"mug\", \"plate\"]}, found " + item.dump());
  const std::string key = item.begin().key();
  const nlohmann::json& v = item.begin().value();
  bool ok = false;
  const Kind kind = kind_of(key, &ok);
  const std::string at = where + "." + key;
  if (!ok) fail(SRP_E_FORMAT, where + ": unknown relation '" + key + "' (expected on, in, near or on_table)");
  if (kind == Kind::OnTable) {
    const nlohmann::json& x = v.is_array() && v.size() == 1 ? v[0] : v;
    return {kind, resolve(catalog, json_token(x, at), at), 0};
  }
  if (!v.is_array() || v.size() != 2)
    fail(SRP_E_FORMAT, at + ": expected [child, " + std::string(kind == Kind::Near ? "parent" : "supporter") + "], found " + v.dump());
  return {kind, resolve(catalog, json_token(v[0], at + "[0]"), at + "[0]"), resolve(catalog, json_token(v[1], at + "[1]"), at + "[1]")};
}

}  // namespace

std::vector<GoalRelation> parse_goal_json(const std::string& text, const Catalog& catalog, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    fail(SRP_E_FORMAT, source + ": malformed JSON: " + e.what());
  }
  std::string where = source;
  if (j.is_object() && j.contains("goal")) {
    j = j["goal"];
    where += ".goal";
  }
  if (j.is_object()) j = nlohmann::json::array({j});
  if (!j.is_array()) fail(SRP_E_FORMAT, where + ": expected an array of relations");
  std::vector<GoalRelation> out;
  for (size_t i = 0; i < j.size(); ++i) out.push_back(json_relation(j[i], catalog, where + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<GoalRelation> parse_goal_pddl(const std::string& text, const Catalog& catalog, const std::string& source) {
  const task::SExpr root = task::parse_sexpr(text, source);
  const task::SExpr* cond = &root;
  if (!root.items.empty() && !root.items[0].is_list && root.items[0].atom == ":goal") {
    if (root.items.size() != 2) fail(SRP_E_FORMAT, task::where(source, root) + "expected (:goal CONDITION)");
    cond = &root.items[1];
  }
  if (!cond->is_list) fail(SRP_E_FORMAT, task::where(source, *cond) + "expected a condition");
  std::vector<const task::SExpr*> atoms;
  if (!cond->items.empty() && !cond->items[0].is_list && cond->items[0].atom == "and") {
    for (size_t i = 1; i < cond->items.size(); ++i) atoms.push_back(&cond->items[i]);
  } else if (!cond->items.empty()) {
    atoms.push_back(cond);
  }
  std::vector<GoalRelation> out;
  for (const task::SExpr* a : atoms) {
    const std::string at = task::where(source, *a);
    if (!a->is_list || a->items.empty() || a->items[0].is_list)
      fail(SRP_E_FORMAT, at + "expected a relation such as (on mug plate)");
    bool ok = false;
    const Kind kind = kind_of(a->items[0].atom, &ok);
    if (!ok) fail(SRP_E_FORMAT, at + "unknown relation '" + a->items[0].atom + "' (expected on, in, near or ontable)");
    const size_t arity = kind == Kind::OnTable ? 1 : 2;
    if (a->items.size() != arity + 1)
      fail(SRP_E_FORMAT, at + "(" + a->items[0].atom + " ...) takes " + std::to_string(arity) + " objects");
    std::vector<int> ids;
    for (size_t k = 1; k <= arity; ++k) {
      if (a->items[k].is_list) fail(SRP_E_FORMAT, task::where(source, a->items[k]) + "expected an object name");
      const std::string w = task::where(source, a->items[k]);
      ids.push_back(resolve(catalog, a->items[k].atom, w.substr(0, w.size() - 2)));
    }
    out.push_back({kind, ids[0], arity == 2 ? ids[1] : 0});
  }
  return out;
}

std::vector<GoalRelation> parse_goal_text(const std::string& text, const Catalog& catalog, const std::string& source) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  const bool json = first != std::string::npos && (text[first] == '[' || text[first] == '{');
  return json ? parse_goal_json(text, catalog, source) : parse_goal_pddl(text, catalog, source);
}

std::string describe_goal(const Catalog& c, const GoalRelation& r) {
  auto nm = [&](int id) {
    const ObjectModel* m = c.find(id);
    return (m ? m->name : std::string("?")) + " (id " + std::to_string(id) + ")";
  };
  switch (r.kind) {
    case Kind::On: return "on(" + nm(r.child_id) + ", " + nm(r.parent_id) + ")";
    case Kind::In: return "in(" + nm(r.child_id) + ", " + nm(r.parent_id) + ")";
    case Kind::OnTable: return "on(" + nm(r.child_id) + ", table)";
    case Kind::Near: return "near(" + nm(r.child_id) + ", " + nm(r.parent_id) + ")";
  }
  return "?";
}

}  // namespace srp::scene
