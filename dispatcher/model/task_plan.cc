#include "dispatcher/model/task_plan.h"

#include <fmt/format.h>

#include <cctype>

namespace fleetplan::dispatcher {

const char* to_string(PlanFailure failure) {
  switch (failure) {
    case PlanFailure::kNone:
      return "none";
    case PlanFailure::kInputError:
      return "input error";
    case PlanFailure::kUnsolvable:
      return "unsolvable";
    case PlanFailure::kLimit:
      return "limit reached";
    case PlanFailure::kInternal:
      return "internal error";
  }
  return "?";
}

std::string PlannedTask::reason() const {
  return ok ? std::string() : fmt::format("{}: {}", to_string(failure), error);
}

PlannedTask PlannedTask::of_graph(ActionGraph graph) {
  PlannedTask out;
  out.ok = true;
  out.graph = std::move(graph);
  return out;
}

double PlanningLatency::delay(const PlannedTask& task) const {
  switch (kind) {
    case Kind::kNone:
      return 0;
    case Kind::kFixed:
      return minutes;
    case Kind::kMeasured:
      return task.planning_seconds * scale / 60.0;
  }
  return 0;
}

std::string PlanningLatency::describe() const {
  switch (kind) {
    case Kind::kNone:
      return "none";
    case Kind::kFixed:
      return fmt::format("{} min", minutes);
    case Kind::kMeasured:
      return fmt::format("measured x{}", scale);
  }
  return "?";
}

std::string make_problem_text(const std::string& domain_name, const std::string& problem_name,
                              const std::string& objects, const std::string& init,
                              const std::string& goal) {
  return fmt::format(
      "(define (problem {})\n  (:domain {})\n  (:objects {})\n  (:init {})\n"
      "  (:goal {}))\n",
      problem_name, domain_name, objects, init, goal);
}

std::string problem_name(const std::string& task_id) {
  std::string name = "task-";
  for (unsigned char c : task_id) name += std::isalnum(c) ? static_cast<char>(c) : '-';
  return name;
}

}  // namespace fleetplan::dispatcher
