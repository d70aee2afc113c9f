// Reading plans in the IPC format, the one Fast Downward and VAL use:
//
//   (unstack b c)
//   (put-down b)     ; anything after a ';' is a comment
//   ; cost = 10 (unit cost)
//
// One `(action arg ...)` per step, names case-insensitive (lower-cased here, as in the lifted
// task). The optional `; cost = N` comment is the cost the planner claims; the validator checks
// it. Temporal plans (`0.000: (a x) [1.000]`) are refused with UnsupportedFeature for now.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/errors.h"

namespace fleetplan::planner {

struct PlanStep {
  std::string action;
  std::vector<std::string> args;
  SourceLocation where;  // the opening parenthesis

  // "(pick-up b a)", the step as a plan prints it.
  std::string to_string() const;
};

struct Plan {
  std::vector<PlanStep> steps;
  std::optional<double> stated_cost;
  std::string file;
  SourceLocation stated_cost_where;  // the `; cost =` comment, when there is one
};

// Throws SyntaxError (with the position of the offending character) on malformed text and
// UnsupportedFeature on a temporal plan.
Plan read_plan(std::string_view text, const std::string& file_name);

// Throws FileError when `path` is missing, a directory or unreadable.
Plan read_plan_file(const std::string& path);

}  // namespace fleetplan::planner
