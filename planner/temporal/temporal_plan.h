// Temporal plans in the IPC format that POPF, OPTIC and VAL use:
//
//   0.000: (goto_waypoint kenny wp0 wp1)  [60.000]
//   60.001: (localise kenny)  [60.000]
//   ; comments after ';'
//
// One `time: (action arg ...) [duration]` per line; an instantaneous action may omit the
// duration. Names are lower-cased, as in the lifted task.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/errors.h"

namespace fleetplan::planner::temporal {

struct TemporalStep {
  double time = 0;
  std::string action;
  std::vector<std::string> args;
  std::optional<double> duration;  // absent for an instantaneous action written without one
  SourceLocation where;            // the line in the plan file

  // "(goto_waypoint kenny wp0 wp1)"
  std::string to_string() const;
};

struct TemporalPlan {
  std::vector<TemporalStep> steps;
  std::string file;

  // The end of the last step (0 for an empty plan).
  double makespan() const;
};

// Throws SyntaxError with the position of the offending line.
TemporalPlan read_temporal_plan(std::string_view text, const std::string& file_name);
// Throws FileError when `path` cannot be read.
TemporalPlan read_temporal_plan_file(const std::string& path);

// The plan in the IPC format, times and durations with three decimals, sorted by time.
std::string format_temporal_plan(const TemporalPlan& plan);

}  // namespace fleetplan::planner::temporal
