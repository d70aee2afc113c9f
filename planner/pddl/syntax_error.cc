#include "planner/pddl/syntax_error.h"

#include <cctype>
#include <string_view>
#include <vector>

namespace fleetplan::planner::pddl {

namespace {

bool is_blank(char c) {
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}

// The first offset at or after i that is not whitespace or inside a comment.
std::size_t skip_blanks(std::string_view text, std::size_t i) {
  while (i < text.size()) {
    if (is_blank(text[i])) {
      ++i;
    } else if (text[i] == ';') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else {
      break;
    }
  }
  return i;
}

// Offsets of the '(' still open before `offset`, outermost first.
std::vector<std::size_t> open_parentheses(std::string_view text, std::size_t offset) {
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    const char c = text[i];
    if (c == ';') {
      while (i + 1 < offset && text[i + 1] != '\n') ++i;
    } else if (c == '(') {
      open.push_back(i);
    } else if (c == ')' && !open.empty()) {
      open.pop_back();
    }
  }
  return open;
}

std::string_view next_token(std::string_view text, std::size_t& i) {
  i = skip_blanks(text, i);
  const std::size_t start = i;
  while (i < text.size() && !is_blank(text[i]) && text[i] != '(' && text[i] != ')' &&
         text[i] != ';') {
    ++i;
  }
  return text.substr(start, i - start);
}

// Just after the last character that is neither blank nor in a comment.
std::size_t end_of_last_token(std::string_view text) {
  std::size_t end = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == ';') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (!is_blank(text[i])) {
      end = i + 1;
    }
  }
  return end;
}

// The token at `at` for "found ...": a parenthesis with the word after it, or a word.
std::string found_at(std::string_view text, std::size_t at) {
  if (text[at] == ')') return "')'";
  std::size_t i = at;
  if (text[at] == '(') {
    ++i;
    return "'(" + std::string(next_token(text, i)) + "'";
  }
  const std::string_view token = next_token(text, i);
  return "'" + std::string(token.empty() ? text.substr(at, 1) : token) + "'";
}

// How a construct reads in a message: "(:action move", "(:predicates", "(at", "(define".
std::string head_of(std::string_view text, std::size_t open) {
  std::size_t i = open + 1;
  const std::string_view first = next_token(text, i);
  std::string head = "(";
  head.append(first);
  if (!first.empty() && first[0] == ':') {
    const std::string_view second = next_token(text, i);
    if (!second.empty() && second[0] != ':') head.append(" ").append(second);
  }
  return head;
}

}  // namespace

SyntaxError make_syntax_error(const SourceText& source, std::size_t offset,
                              const std::string& expected) {
  const std::string_view text = source.text();
  const std::size_t at = skip_blanks(text, offset);
  const bool at_end = at >= text.size();
  // At the end of the file, point just after the last token, not at an empty last line.
  SourceLocation where = source.location_at(at_end ? end_of_last_token(text) : at);
  std::string message = at_end ? "unexpected end of file: " : "";

  if (expected == "')'") {
    const std::vector<std::size_t> open = open_parentheses(text, at);
    if (open.empty()) {
      message += "expected ')'";
    } else {
      // At the end of the file every enclosing construct is open and the innermost one says
      // little; the one directly inside (define ...) tells where the text was cut.
      const std::size_t opener = at_end && open.size() >= 2 ? open[1] : open.back();
      message += "expected ')' to close " + head_of(text, opener);
      const SourceLocation opened = source.location_at(opener);
      if (at_end || opened.line != where.line) {
        message += " from line " + std::to_string(opened.line);
      }
    }
  } else if (expected == "end of file") {
    message = text[at] == ')' ? "unbalanced ')': nothing is left open for it to close"
                              : "unexpected text after the end of (define ...)";
  } else {
    message += "expected " + expected;
  }
  if (!at_end && expected != "end of file") message += ", found " + found_at(text, at);
  return SyntaxError(std::move(where), std::move(message));
}

}  // namespace fleetplan::planner::pddl
