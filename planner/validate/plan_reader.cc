#include "planner/validate/plan_reader.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/lifted_task.h"

namespace fleetplan::planner {

std::string PlanStep::to_string() const {
  std::string s = "(" + action;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

namespace {

// A cursor over the plan text that knows its line and column, so that every error points at
// the character that caused it.
class Scanner {
 public:
  Scanner(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      line_start_ = pos_ + 1;
    }
    ++pos_;
  }
  void skip_blanks_in_line() {
    while (!at_end() && peek() != '\n' && std::isspace(static_cast<unsigned char>(peek()))) {
      advance();
    }
  }
  // The rest of the current line, consumed (without the newline).
  std::string_view rest_of_line() {
    const std::size_t start = pos_;
    while (!at_end() && peek() != '\n') advance();
    return text_.substr(start, pos_ - start);
  }
  // A name: everything up to whitespace, a parenthesis or a comment.
  std::string name() {
    std::string s;
    while (!at_end()) {
      const char c = peek();
      if (std::isspace(static_cast<unsigned char>(c)) || c == '(' || c == ')' || c == ';') break;
      s += c;
      advance();
    }
    return lower(s);
  }

  SourceLocation location() const {
    std::size_t end = text_.find('\n', line_start_);
    if (end == std::string_view::npos) end = text_.size();
    std::string line_text(text_.substr(line_start_, end - line_start_));
    if (!line_text.empty() && line_text.back() == '\r') line_text.pop_back();
    return {file_, line_, static_cast<int>(pos_ - line_start_) + 1, std::move(line_text)};
  }

 private:
  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 1;
};

// "; cost = 12 (unit cost)" -> 12; anything else is an ordinary comment.
std::optional<double> parse_cost_comment(std::string_view comment) {
  std::string s(comment.substr(1));  // drop the ';'
  std::size_t i = s.find_first_not_of(" \t");
  if (i == std::string::npos || s.compare(i, 4, "cost") != 0) return std::nullopt;
  i = s.find_first_not_of(" \t", i + 4);
  if (i == std::string::npos || s[i] != '=') return std::nullopt;
  const char* begin = s.c_str() + i + 1;
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin) return std::nullopt;
  return value;
}

PlanStep read_step(Scanner& in) {
  PlanStep step;
  step.where = in.location();
  in.advance();  // '('
  while (true) {
    while (!in.at_end() && std::isspace(static_cast<unsigned char>(in.peek()))) in.advance();
    if (in.at_end()) {
      throw SyntaxError(step.where, "expected ')' to close this plan step");
    }
    const char c = in.peek();
    if (c == ')') {
      in.advance();
      break;
    }
    if (c == '(' || c == ';') {
      throw SyntaxError(in.location(), std::string("unexpected '") + c + "' inside a plan step");
    }
    (step.action.empty() ? step.action : step.args.emplace_back()) = in.name();
  }
  if (step.action.empty()) throw SyntaxError(step.where, "expected an action name after '('");
  return step;
}

}  // namespace

Plan read_plan(std::string_view text, const std::string& file_name) {
  Plan plan;
  plan.file = file_name;
  Scanner in(text, file_name);
  while (!in.at_end()) {
    const char c = in.peek();
    if (std::isspace(static_cast<unsigned char>(c))) {
      in.advance();
    } else if (c == ';') {
      const SourceLocation where = in.location();
      if (auto cost = parse_cost_comment(in.rest_of_line())) {
        plan.stated_cost = cost;
        plan.stated_cost_where = where;
      }
    } else if (c == '(') {
      plan.steps.push_back(read_step(in));
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      throw UnsupportedFeature(in.location(),
                               "temporal plans ('TIME: (action ...) [DURATION]') are not "
                               "supported yet; expected '(action arg ...)'");
    } else {
      throw SyntaxError(in.location(),
                        std::string("expected '(' to start a plan step, found '") + c + "'");
    }
  }
  return plan;
}

Plan read_plan_file(const std::string& path) {
  return read_plan(read_text_file(path, "plan file"), path);
}

}  // namespace fleetplan::planner
