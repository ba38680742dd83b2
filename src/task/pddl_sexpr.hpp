// PDDL text as a tree of s-expressions, each node with its line and column, so that the parser
// can say "domain.pddl:12:5: expected ')'". Comments (';' to end of line) are skipped; names are
// lower-cased (PDDL is case-insensitive).
#pragma once

#include <string>
#include <vector>

namespace srp::task {

struct SExpr {
  bool is_list = false;
  std::string atom;            // when !is_list
  std::vector<SExpr> items;    // when is_list
  int line = 1, column = 1;    // 1-based position of the atom or of the '('
};

// Parses exactly one top-level list. `source` names the text in errors (a file name), e.g.
// "domain.pddl:3:1: unexpected end of input, expected ')' to close the '(' at 1:1". SRP_E_FORMAT.
SExpr parse_sexpr(const std::string& text, const std::string& source);

// "domain.pddl:12:5: " for a node.
std::string where(const std::string& source, const SExpr& e);

}  // namespace srp::task
