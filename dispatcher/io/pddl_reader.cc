// The `pddl` section of a scenario and the tasks given as PDDL (docs/scenarios.md).
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "dispatcher/io/planning_scenario.h"
#include "dispatcher/io/reader_parts.h"
#include "planner/pddl/front_end.h"
#include "planner/search/planner_configs.h"

namespace fleetplan::dispatcher {

namespace {

namespace fs = std::filesystem;

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// Paths in a scenario are relative to the scenario's folder.
std::string resolve(const std::string& scenario_file, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute()) return path;
  return (fs::path(scenario_file).parent_path() / p).lexically_normal().string();
}

std::vector<std::string> read_names(const YamlField& field) {
  std::vector<std::string> names;
  for (const YamlField& item : field.items()) {
    names.push_back(lower(item.text()));
    if (names.back().empty()) item.fail("a name must not be empty");
  }
  if (names.empty()) field.fail("give at least one type");
  return names;
}

double read_minutes(const YamlField& field) {
  const double value = field.number();
  if (value < 0) field.fail(fmt::format("a duration must be >= 0 minutes, got {}", value));
  return value;
}

// The schema named by `key` (a YAML key), which must be an action of the domain.
std::string schema_name(const YamlField& value, const std::string& key,
                        const PlanningScenario& planning) {
  const std::string name = lower(key);
  const auto& known = planning.domain_actions;
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    value.fail(fmt::format("domain '{}' has no action '{}' (actions: {})", planning.domain_name,
                           key, fmt::join(known, ", ")));
  }
  return name;
}

void read_planner(const YamlField& field, PlanningScenario& out) {
  field.expect_keys({"search", "time_limit", "memory_limit", "threads"});
  if (auto search = field.find("search")) {
    out.planner.config = search->text();
    if (!planner::is_config(out.planner.config)) {
      search->fail(fmt::format("unknown search configuration '{}' (known: {})", out.planner.config,
                               fmt::join(planner::config_names(), ", ")));
    }
  }
  if (auto limit = field.find("time_limit")) {
    out.planner.time_limit_s = limit->number();
    if (out.planner.time_limit_s < 0) limit->fail("time_limit must be >= 0 seconds (0: none)");
  }
  if (auto memory = field.find("memory_limit")) {
    const auto mb = memory->integer();
    if (mb < 0) memory->fail("memory_limit must be >= 0 MB (0: none)");
    out.planner.memory_limit_mb = static_cast<std::size_t>(mb);
  }
  if (auto threads = field.find("threads")) {
    const auto n = threads->integer();
    if (n < 0 || n > 256) threads->fail(fmt::format("threads must be in 0..256, got {}", n));
    out.planner_threads = static_cast<int>(n);
  }
}

SchemaMapping read_schema(const YamlField& field, const std::vector<std::string>& parameters) {
  field.expect_keys({"capability", "location", "duration"});
  SchemaMapping schema;
  if (auto capability = field.find("capability")) {
    schema.capability = capability->text();
    if (schema.capability.empty()) capability->fail("a capability must not be empty");
  }
  if (auto location = field.find("location")) {
    schema.location_parameter = lower(location->text());
    if (std::find(parameters.begin(), parameters.end(), schema.location_parameter) ==
        parameters.end()) {
      location->fail(fmt::format("the action has no parameter '{}' (parameters: {})",
                                 location->text(), fmt::join(parameters, " ")));
    }
  }
  if (auto duration = field.find("duration")) schema.duration = read_minutes(*duration);
  return schema;
}

std::string problem_name(const std::string& task_id) {
  std::string name = "task-";
  for (unsigned char c : task_id) name += std::isalnum(c) ? static_cast<char>(c) : '-';
  return name;
}

}  // namespace

void read_pddl_section(const YamlField& field, const std::string& scenario_file,
                       const PlaceBook& places, PlanningScenario& out) {
  field.expect_keys({"domain", "planner", "actions", "location_types", "robot_types",
                     "default_duration", "objects", "init"});
  out.scenario_file = scenario_file;
  const YamlField domain = field.require("domain");
  out.domain_file = resolve(scenario_file, domain.text());
  std::string text;
  try {
    text = planner::pddl::read_file(out.domain_file);
  } catch (const planner::FileError& e) {
    domain.fail("cannot read domain '" + out.domain_file + "': " + e.message());
  }
  // Syntax errors point into the domain file itself.
  const planner::pddl::ast::Domain ast = planner::pddl::parse_domain(text, out.domain_file);
  out.domain_name = lower(ast.name.text);
  std::map<std::string, std::vector<std::string>> parameters;
  for (const auto& action : ast.actions) {
    const std::string name = lower(action.name.text);
    out.domain_actions.push_back(name);
    for (const auto& group : action.parameters) {
      for (const auto& variable : group.variables) parameters[name].push_back(lower(variable.text));
    }
  }
  for (const auto& action : ast.durative_actions)
    out.domain_actions.push_back(lower(action.name.text));

  if (auto planner_field = field.find("planner")) read_planner(*planner_field, out);
  if (auto actions = field.find("actions")) {
    for (const auto& [key, value] : actions->entries()) {
      const std::string name = schema_name(value, key, out);
      out.mapping.schemas[name] = read_schema(value, parameters[name]);
    }
  }
  if (auto types = field.find("location_types")) out.mapping.location_types = read_names(*types);
  if (auto types = field.find("robot_types")) out.mapping.robot_types = read_names(*types);
  if (auto duration = field.find("default_duration")) {
    out.mapping.default_duration = read_minutes(*duration);
  }
  if (auto objects = field.find("objects")) out.world_objects = objects->text();
  if (auto init = field.find("init")) out.world_init = init->text();

  // PDDL objects name places by the scenario's locations and the road map's waypoints.
  for (const Waypoint& w : places.map->waypoints()) {
    out.mapping.places[lower(w.name)] = {w.name, w.point, places.map->find_waypoint(w.name)};
  }
  for (const auto& [name, location] : places.named) out.mapping.places[lower(name)] = location;
}

TaskPlanRequest read_pddl_task(const Task& task, const PddlTaskFields& fields,
                               const PlanningScenario& planning) {
  TaskPlanRequest request;
  request.task_id = task.id;
  request.domain_file = planning.domain_file;
  request.planner = planning.planner;
  if (fields.problem) {
    request.problem_file = resolve(planning.scenario_file, fields.problem->text());
    std::error_code error;
    if (!fs::is_regular_file(request.problem_file, error)) {
      fields.problem->fail("cannot read problem file '" + request.problem_file + "'");
    }
  } else {
    request.problem_text =
        make_problem_text(planning.domain_name, problem_name(task.id), planning.world_objects,
                          planning.world_init, fields.goal->text());
    // A malformed goal is reported at the goal field rather than in the generated text.
    try {
      planner::pddl::parse_problem(request.problem_text, "goal");
    } catch (const planner::SyntaxError& e) {
      fields.goal->fail("not a PDDL goal over the `pddl` section's objects: " + e.message());
    }
  }
  if (fields.durations) {
    for (const auto& [key, value] : fields.durations->entries()) {
      request.durations[schema_name(value, key, planning)] = read_minutes(value);
    }
  }
  return request;
}

}  // namespace fleetplan::dispatcher
