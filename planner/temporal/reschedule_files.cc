#include "planner/temporal/reschedule_files.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <unordered_map>

#include "planner/pddl/build_context.h"
#include "planner/pddl/front_end.h"

namespace fleetplan::planner::temporal {

namespace {

SourceLocation at(const std::string& file, const YAML::Mark& mark) {
  SourceLocation where;
  where.file = file;
  where.line = mark.line + 1;
  where.column = mark.column + 1;
  return where;
}

}  // namespace

StepDurations read_step_durations(const std::string& path, const LiftedTask& task) {
  const std::string text = read_text_file(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SyntaxError(at(path, e.mark), "durations file: " + e.msg);
  }
  StepDurations out;
  if (root.IsNull()) return out;
  if (!root.IsMap()) {
    throw SemanticError(at(path, root.Mark()),
                        "durations file: expected a map from schema name to duration");
  }
  for (const auto& entry : root) {
    const std::string name = planner::lower(entry.first.as<std::string>());
    double value = -1;
    try {
      value = entry.second.as<double>();
    } catch (const YAML::Exception&) {
      value = -1;
    }
    if (!(value >= 0)) {
      throw SemanticError(at(path, entry.second.Mark()),
                          "durations file: the duration of '" + name + "' must be a number >= 0");
    }
    if (name == "default") {
      out.fallback = value;
    } else if (task.find_action(name) < 0) {
      throw SemanticError(at(path, entry.first.Mark()),
                          "durations file: the domain has no action '" + name + "'");
    } else {
      out.by_schema[name] = value;
    }
  }
  return out;
}

RescheduleResult reschedule_plan(const LiftedTask& lifted, const GroundTask& ground,
                                 const std::vector<OperatorId>& plan,
                                 const StepDurations& durations, const RescheduleOptions& options) {
  std::vector<double> step_durations;
  for (OperatorId op : plan) {
    const std::string& schema = lifted.actions.at(ground.operators.at(op).action).name;
    const auto it = durations.by_schema.find(schema);
    step_durations.push_back(it == durations.by_schema.end() ? durations.fallback : it->second);
  }
  RescheduleResult result;
  result.schedule = reschedule(ground, plan, step_durations, options);
  result.plan = to_temporal_plan(ground, result.schedule);
  return result;
}

std::vector<OperatorId> operators_of(const GroundTask& ground,
                                     const std::vector<std::string>& step_names) {
  std::unordered_map<std::string, OperatorId> by_name;
  for (OperatorId id = 0; id < ground.num_operators(); ++id) {
    by_name.emplace(ground.operators[id].name, id);
  }
  std::vector<OperatorId> plan;
  for (std::size_t i = 0; i < step_names.size(); ++i) {
    const auto it = by_name.find(step_names[i]);
    if (it == by_name.end()) {
      throw InputError(
          {}, fmt::format("plan step {} {} is no ground action of the task", i + 1, step_names[i]));
    }
    plan.push_back(it->second);
  }
  return plan;
}

std::string format_schedule(const RescheduleResult& result) {
  return format_temporal_plan(result.plan) +
         fmt::format("; makespan = {:.3f} (sequential {:.3f})\n", result.schedule.makespan,
                     result.schedule.sequential_makespan);
}

}  // namespace fleetplan::planner::temporal
