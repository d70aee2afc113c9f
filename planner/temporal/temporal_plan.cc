#include "planner/temporal/temporal_plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "planner/lifted_task.h"
#include "planner/pddl/front_end.h"

namespace fleetplan::planner::temporal {

namespace {

// A cursor over one line; errors point at the current column.
class LineParser {
 public:
  LineParser(std::string_view line, SourceLocation where) : line_(line), where_(std::move(where)) {}

  void skip_space() {
    while (pos_ < line_.size() && std::isspace(static_cast<unsigned char>(line_[pos_]))) ++pos_;
  }
  bool at_end() {
    skip_space();
    return pos_ >= line_.size();
  }
  bool accept(char c) {
    skip_space();
    if (pos_ < line_.size() && line_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void expect(char c, const char* what) {
    if (!accept(c)) fail(std::string("expected ") + what);
  }
  double number(const char* what) {
    skip_space();
    const std::string rest(line_.substr(pos_));
    char* end = nullptr;
    const double value = std::strtod(rest.c_str(), &end);
    if (end == rest.c_str()) fail(std::string("expected ") + what);
    pos_ += static_cast<std::size_t>(end - rest.c_str());
    return value;
  }
  std::string name() {
    skip_space();
    const std::size_t begin = pos_;
    while (pos_ < line_.size() && !std::isspace(static_cast<unsigned char>(line_[pos_])) &&
           line_[pos_] != '(' && line_[pos_] != ')') {
      ++pos_;
    }
    if (begin == pos_) fail("expected a name");
    return lower(line_.substr(begin, pos_ - begin));
  }
  [[noreturn]] void fail(const std::string& message) const {
    SourceLocation at = where_;
    at.column = static_cast<int>(pos_) + 1;
    throw SyntaxError(at, message);
  }

 private:
  std::string_view line_;
  SourceLocation where_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string TemporalStep::to_string() const {
  std::string s = "(" + action;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

double TemporalPlan::makespan() const {
  double end = 0;
  for (const auto& s : steps) end = std::max(end, s.time + s.duration.value_or(0));
  return end;
}

TemporalPlan read_temporal_plan(std::string_view text, const std::string& file_name) {
  TemporalPlan plan;
  plan.file = file_name;
  int line_number = 0;
  while (!text.empty()) {
    const std::size_t newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
    ++line_number;
    SourceLocation where{file_name, line_number, 1, std::string(line)};
    if (const std::size_t comment = line.find(';'); comment != std::string_view::npos) {
      line = line.substr(0, comment);
    }
    LineParser p(line, where);
    if (p.at_end()) continue;
    TemporalStep step;
    step.where = where;
    step.time = p.number("a start time");
    p.expect(':', "':' after the start time");
    p.expect('(', "'(' to open the action");
    step.action = p.name();
    while (!p.accept(')')) {
      if (p.at_end()) p.fail("expected ')' to close the action");
      step.args.push_back(p.name());
    }
    if (p.accept('[')) {
      step.duration = p.number("a duration");
      p.expect(']', "']' after the duration");
    }
    if (!p.at_end()) p.fail("unexpected text after the step");
    if (step.time < 0) p.fail("negative start time");
    if (step.duration && *step.duration < 0) p.fail("negative duration");
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

TemporalPlan read_temporal_plan_file(const std::string& path) {
  return read_temporal_plan(read_text_file(path), path);
}

std::string format_temporal_plan(const TemporalPlan& plan) {
  std::vector<const TemporalStep*> order;
  for (const auto& s : plan.steps) order.push_back(&s);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto* a, const auto* b) { return a->time < b->time; });
  std::string out;
  for (const TemporalStep* s : order) {
    out += fmt::format("{:.3f}: {}", s->time, s->to_string());
    if (s->duration) out += fmt::format("  [{:.3f}]", *s->duration);
    out += "\n";
  }
  return out;
}

}  // namespace fleetplan::planner::temporal
