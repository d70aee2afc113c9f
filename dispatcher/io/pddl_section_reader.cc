// The `pddl` section of a scenario and the tasks given as PDDL (docs/scenarios.md).
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <ranges>
#include <set>

#include "dispatcher/io/planning_scenario.h"
#include "dispatcher/io/reader_parts.h"
#include "planner/pddl/front_end.h"
#include "planner/pddl/signature.h"
#include "planner/search/planner_configs.h"

namespace fleetplan::dispatcher {

namespace {

namespace fs = std::filesystem;

using planner::lower;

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

// search, time_limit, memory_limit: of the `pddl.planner` section, or of one task's `planner`
// (its own budget; what it does not give stays the section's).
void read_planner_options(const YamlField& field, planner::PlannerOptions& out) {
  if (auto search = field.find("search")) {
    out.config = search->text();
    if (!planner::is_config(out.config)) {
      search->fail(fmt::format("unknown search configuration '{}' (known: {})", out.config,
                               fmt::join(planner::config_names(), ", ")));
    }
  }
  if (auto limit = field.find("time_limit")) {
    out.time_limit_s = limit->number();
    if (out.time_limit_s < 0) limit->fail("time_limit must be >= 0 seconds (0: none)");
  }
  if (auto memory = field.find("memory_limit")) {
    const auto mb = memory->integer();
    if (mb < 0) memory->fail("memory_limit must be >= 0 MB (0: none)");
    out.memory_limit_mb = static_cast<std::size_t>(mb);
  }
}

void read_planner(const YamlField& field, PlanningScenario& out) {
  field.expect_keys({"search", "time_limit", "memory_limit", "threads"});
  read_planner_options(field, out.planner);
  if (auto threads = field.find("threads")) {
    const auto n = threads->integer();
    if (n < 0 || n > 256) threads->fail(fmt::format("threads must be in 0..256, got {}", n));
    out.planner_threads = static_cast<int>(n);
  }
}

// none | measured | <minutes>; with measured, `scale` simulated seconds per wall second.
void read_latency(const YamlField& field, const std::optional<YamlField>& scale,
                  PlanningLatency& out) {
  const std::string text = lower(field.text());
  if (text == "none") {
    out.kind = PlanningLatency::Kind::kNone;
  } else if (text == "measured") {
    out.kind = PlanningLatency::Kind::kMeasured;
  } else if (field.is_number()) {
    out.kind = PlanningLatency::Kind::kFixed;
    out.minutes = read_minutes(field);
  } else {
    field.fail("planning_latency must be none, measured or a number of minutes, got '" +
               field.text() + "'");
  }
  if (scale) {
    if (out.kind != PlanningLatency::Kind::kMeasured) {
      scale->fail("planning_latency_scale applies to planning_latency: measured only");
    }
    out.scale = scale->number();
    if (out.scale <= 0) {
      scale->fail(
          fmt::format("planning_latency_scale must be > 0 (simulated seconds per wall "
                      "second), got {}",
                      out.scale));
    }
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

bool read_bool(const YamlField& field) {
  const std::string text = lower(field.text());
  if (text == "true") return true;
  if (text == "false") return false;
  field.fail("expected true or false, got '" + field.text() + "'");
}

// Placeholder robots (docs/end-to-end.md, "Placeholder robots"): one per domain robot type the
// fleet has, in fleet order, unless pddl.placeholders gives counts; the fleet's types must be
// domain robot types (or be mapped to one by pddl.fleet_types).
void read_placeholders(const YamlField& field, const YamlField& root,
                       const std::vector<Robot>& robots, PlanningScenario& out) {
  const TypeTree& types = out.domain_types;
  const std::vector<std::string> robot_types = types.subtypes_of(out.mapping.robot_types);
  const std::string known = robot_types.empty() ? std::string("none: see pddl.robot_types")
                                                : fmt::format("{}", fmt::join(robot_types, ", "));
  const auto robot_type = [&](const YamlField& at, const std::string& name, const std::string& what,
                              const std::string& hint = "") {
    const std::string type = lower(name);
    if (std::find(robot_types.begin(), robot_types.end(), type) == robot_types.end()) {
      at.fail(fmt::format("{} '{}' is not a robot type of domain '{}' (robot types: {}){}", what,
                          name, out.domain_name, known, hint));
    }
    return type;
  };
  std::map<std::string, std::string> fleet_types;
  if (auto map = field.find("fleet_types")) {
    for (const auto& [key, value] : map->entries()) {
      // (a copy: clang 14 cannot capture a structured binding - the fuzz build)
      const std::string wanted = lower(key);
      const bool used = std::any_of(robots.begin(), robots.end(),
                                    [&](const Robot& r) { return lower(r.type) == wanted; });
      if (!used) value.fail(fmt::format("no robot of the fleet has type '{}'", key));
      fleet_types[lower(key)] = robot_type(value, value.text(), "type");
    }
  }
  // Which tasks get placeholders: goals always, problem files with placeholder_problems.
  if (auto problems = field.find("placeholder_problems")) {
    out.placeholders.problems = read_bool(*problems);
  }
  // A file without tasks is a live fleet (fleetplan serve): its goal tasks come later.
  bool generate = out.placeholders.problems;
  const auto tasks = root.find("tasks");
  if (!tasks || (tasks->is_sequence() && tasks->items().empty())) generate = true;
  if (tasks && tasks->is_sequence()) {
    for (const YamlField& task : tasks->items())
      generate = generate || (task.is_map() && task.find("goal"));
  }

  std::vector<std::pair<std::string, int>> counts;  // domain type -> how many, fleet order
  const std::vector<YamlField> robot_fields = root.require("robots").items();
  for (std::size_t i = 0; i < robots.size() && i < robot_fields.size(); ++i) {
    if (robots[i].type.empty()) continue;  // an untyped robot makes no placeholder
    const std::string scenario_type = lower(robots[i].type);
    std::string type = scenario_type;
    if (const auto it = fleet_types.find(scenario_type); it != fleet_types.end()) {
      type = it->second;
    } else if (generate) {
      robot_type(robot_fields[i].require("type"), robots[i].type,
                 fmt::format("robot '{}': type", robots[i].name),
                 "; placeholders are generated from the fleet's types: map it to one in "
                 "pddl.fleet_types");
    }
    if (std::none_of(counts.begin(), counts.end(), [&](const auto& c) { return c.first == type; }))
      counts.emplace_back(type, 1);
  }
  if (auto given = field.find("placeholders")) {
    for (const auto& [key, value] : given->entries()) {
      const std::string type = robot_type(value, key, "placeholder type");
      const bool in_fleet = std::any_of(counts.begin(), counts.end(), [&](const auto& c) {
        return types.is_subtype(c.first, type);
      });
      if (!in_fleet) {
        // (no std::views::keys: clang 14 with libstdc++ 12 cannot compile it - the fuzz build)
        std::string names;
        for (const auto& c : counts) names += (names.empty() ? "" : ", ") + c.first;
        value.fail(
            fmt::format("no robot of the fleet is a '{}' (its domain types: {})", key, names));
      }
      const auto n = value.integer();
      if (n < 0 || n > 100) value.fail(fmt::format("a count must be in 0..100, got {}", n));
      auto it = std::find_if(counts.begin(), counts.end(),
                             [&](const auto& c) { return c.first == type; });
      if (it == counts.end()) {
        counts.emplace_back(type, static_cast<int>(n));
      } else {
        it->second = static_cast<int>(n);
      }
    }
  }
  if (auto init = field.find("placeholder_init")) {
    for (const auto& [key, value] : init->entries()) {
      const std::string type = robot_type(value, key, "placeholder type");
      const std::string text = value.text();
      if (text.find("{name}") == std::string::npos) {
        value.fail(
            "an init template names its placeholder as {name}, e.g. \"(robot_at {name} wp0)\"");
      }
      try {
        planner::pddl::parse_problem(make_problem_text(out.domain_name, "template", "x - " + type,
                                                       expand_template(text, "x"), "(and)"),
                                     "template");
      } catch (const planner::SyntaxError& e) {
        value.fail("not PDDL init facts: " + e.message());
      }
      out.placeholders.init[type] = text;
    }
  }
  if (!generate) return;
  out.placeholders.robots = make_placeholders(counts);
  // The world of the goals: the objects it declares itself win.
  const std::set<std::string> declared = declared_objects(
      make_problem_text(out.domain_name, "world", out.world_objects, out.world_init, "(and)"));
  const PlaceholderText text = placeholder_text(out.placeholders, types, declared);
  out.world_objects += (out.world_objects.empty() ? "" : " ") + text.objects;
  out.world_init += (out.world_init.empty() ? "" : " ") + text.init;
}

}  // namespace

void read_pddl_section(const YamlField& field, const std::string& scenario_file,
                       const PlaceBook& places, const YamlField& root,
                       const std::vector<Robot>& robots, PlanningScenario& out) {
  field.expect_keys({"domain", "planner", "actions", "location_types", "robot_types",
                     "default_duration", "objects", "init", "planning_latency",
                     "planning_latency_scale", "placeholders", "placeholder_init",
                     "placeholder_problems", "fleet_types"});
  out.scenario_file = scenario_file;
  const YamlField domain = field.require("domain");
  out.domain_file = resolve(scenario_file, domain.text());
  std::string text;
  try {
    text = planner::read_text_file(out.domain_file);
  } catch (const planner::FileError& e) {
    domain.fail("cannot read domain '" + out.domain_file + "': " + e.message());
  }
  // Syntax errors point into the domain file itself.
  out.domain = std::make_shared<const planner::pddl::ast::Domain>(
      planner::pddl::parse_domain(text, out.domain_file));
  // From here on the domain is its signature (types, schemas): the AST is the planner's.
  const planner::pddl::DomainSignature domain_signature = planner::pddl::signature(*out.domain);
  out.domain_name = domain_signature.name;
  out.domain_types = TypeTree(domain_signature);
  std::map<std::string, std::vector<std::string>> parameters;
  for (const auto& schema : domain_signature.schemas) {
    out.domain_actions.push_back(schema.name);
    parameters[schema.name] = schema.parameters;
  }

  if (auto planner_field = field.find("planner")) read_planner(*planner_field, out);
  if (auto latency = field.find("planning_latency")) {
    read_latency(*latency, field.find("planning_latency_scale"), out.latency);
  } else if (auto scale = field.find("planning_latency_scale")) {
    scale->fail("planning_latency_scale needs planning_latency: measured");
  }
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
  read_placeholders(field, root, robots, out);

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
  request.domain = planning.domain;  // parsed once: no task parses it again
  request.planner = planning.planner;
  if (fields.problem) {
    request.problem_file = resolve(planning.scenario_file, fields.problem->text());
    std::error_code error;
    if (!fs::is_regular_file(request.problem_file, error)) {
      fields.problem->fail("cannot read problem file '" + request.problem_file + "'");
    }
    if (planning.placeholders.problems) {
      // The problem's own objects win; the planner reports a malformed problem at its position.
      const std::string text = planner::read_text_file(request.problem_file);
      request.problem_text = add_to_problem(
          text,
          placeholder_text(planning.placeholders, planning.domain_types, declared_objects(text)));
    }
  } else {
    request.goal = fields.goal->text();
    request.problem_text =
        make_problem_text(planning.domain_name, problem_name(task.id), planning.world_objects,
                          planning.world_init, request.goal);
    // A malformed goal is reported at the goal field rather than in the generated text.
    try {
      planner::pddl::parse_problem(request.problem_text, "goal");
    } catch (const planner::SyntaxError& e) {
      fields.goal->fail("not a PDDL goal over the `pddl` section's objects: " + e.message());
    }
  }
  if (fields.planner) {
    fields.planner->expect_keys({"search", "time_limit", "memory_limit"});
    read_planner_options(*fields.planner, request.planner);
  }
  if (fields.durations) {
    for (const auto& [key, value] : fields.durations->entries()) {
      request.durations[schema_name(value, key, planning)] = read_minutes(value);
    }
  }
  return request;
}

}  // namespace fleetplan::dispatcher
