// Tokenizer + s-expression reader with positions (iterative: deep nesting cannot overflow the stack).
#include "task/pddl_sexpr.hpp"

#include "core/error.hpp"

#include <cctype>

namespace srp::task {

std::string where(const std::string& source, const SExpr& e) {
  return source + ":" + std::to_string(e.line) + ":" + std::to_string(e.column) + ": ";
}

namespace {

struct Cursor {
  const std::string& text;
  size_t pos = 0;
  int line = 1, column = 1;

  bool done() const { return pos >= text.size(); }
  char peek() const { return text[pos]; }
  void advance() {
    if (text[pos] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    ++pos;
  }
  void skip_space_and_comments() {
    while (!done()) {
      const char c = peek();
      if (c == ';') {
        while (!done() && peek() != '\n') advance();
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        advance();
      } else {
        return;
      }
    }
  }
};

std::string pos_str(const std::string& source, int line, int column) {
  return source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

}  // namespace

SExpr parse_sexpr(const std::string& text, const std::string& source) {
  Cursor c{text};
  c.skip_space_and_comments();
  if (c.done()) fail(SRP_E_FORMAT, pos_str(source, c.line, c.column) + "empty input, expected '('");
  if (c.peek() != '(')
    fail(SRP_E_FORMAT, pos_str(source, c.line, c.column) + "expected '(', found '" + std::string(1, c.peek()) + "'");
  SExpr root;
  root.is_list = true;
  root.line = c.line;
  root.column = c.column;
  c.advance();
  std::vector<SExpr*> stack{&root};
  while (!stack.empty()) {
    c.skip_space_and_comments();
    if (c.done()) {
      const SExpr& open = *stack.back();
      fail(SRP_E_FORMAT, pos_str(source, c.line, c.column) + "unexpected end of input, expected ')' to close the '(' at " +
                             std::to_string(open.line) + ":" + std::to_string(open.column));
    }
    const char ch = c.peek();
    if (ch == ')') {
      c.advance();
      stack.pop_back();
      continue;
    }
    SExpr node;
    node.line = c.line;
    node.column = c.column;
    if (ch == '(') {
      c.advance();
      node.is_list = true;
      stack.back()->items.push_back(std::move(node));
      stack.push_back(&stack.back()->items.back());
      continue;
    }
    while (!c.done()) {
      const char d = c.peek();
      if (d == '(' || d == ')' || d == ';' || std::isspace(static_cast<unsigned char>(d))) break;
      if (!std::isprint(static_cast<unsigned char>(d)))
        fail(SRP_E_FORMAT, pos_str(source, c.line, c.column) + "unexpected character (code " +
                               std::to_string(int(static_cast<unsigned char>(d))) + ")");
      node.atom += char(std::tolower(static_cast<unsigned char>(d)));
      c.advance();
    }
    stack.back()->items.push_back(std::move(node));
  }
  c.skip_space_and_comments();
  if (!c.done())
    fail(SRP_E_FORMAT, pos_str(source, c.line, c.column) + "unexpected text after the closing ')' of the '(' at " +
                           std::to_string(root.line) + ":" + std::to_string(root.column));
  return root;
}

}  // namespace srp::task
