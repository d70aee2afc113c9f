#include "dispatcher/io/scenario_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "dispatcher/io/planning_scenario.h"
#include "dispatcher/io/reader_parts.h"
#include "dispatcher/io/scenario_error.h"
#include "dispatcher/io/scenario_time.h"

namespace fleetplan::dispatcher {

namespace {

// A coordinate closer than this to a waypoint is that waypoint.
constexpr double kOnWaypoint = 1e-6;

std::string read_name(const YamlField& field) {
  const std::string name = field.text();
  if (name.empty()) field.fail("a name must not be empty");
  return name;
}

Point read_point(const YamlField& field) {
  const auto items = field.items();
  if (items.size() != 2) field.fail(fmt::format("expected [x, y], got {} values", items.size()));
  return {items[0].number(), items[1].number()};
}

Map read_map(const YamlField& field) {
  field.expect_keys({"waypoints", "edges"});
  std::vector<Waypoint> waypoints;
  std::map<std::string, int> index;
  const YamlField waypoint_list = field.require("waypoints");
  for (const YamlField& item : waypoint_list.items()) {
    item.expect_keys({"name", "x", "y"});
    const YamlField name_field = item.require("name");
    Waypoint w{read_name(name_field), {item.require("x").number(), item.require("y").number()}};
    if (!index.emplace(w.name, static_cast<int>(waypoints.size())).second) {
      name_field.fail("duplicate waypoint '" + w.name + "'");
    }
    waypoints.push_back(std::move(w));
  }
  if (waypoints.empty()) waypoint_list.fail("a road map needs at least one waypoint");

  std::vector<RoadEdge> edges;
  if (auto edge_list = field.find("edges")) {
    for (const YamlField& item : edge_list->items()) {
      item.expect_keys({"from", "to", "length"});
      auto endpoint = [&](const char* key) {
        const YamlField end = item.require(key);
        const auto it = index.find(end.text());
        if (it == index.end()) end.fail("unknown waypoint '" + end.text() + "'");
        return it->second;
      };
      RoadEdge edge{endpoint("from"), endpoint("to"), -1};
      if (edge.from == edge.to) item.fail("an edge must join two different waypoints");
      if (auto length = item.find("length")) {
        edge.length = length->number();
        if (edge.length <= 0) length->fail(fmt::format("length must be > 0, got {}", edge.length));
      }
      edges.push_back(edge);
    }
  }
  try {
    return Map(std::move(waypoints), std::move(edges));
  } catch (const std::invalid_argument& e) {
    field.fail(e.what());
  }
}

// A point must be a waypoint when the scenario has a road map (geometry.h).
Location locate_point(const YamlField& field, const Point& point, const Map& map) {
  Location location{"", point, -1};
  if (!map.is_road_map()) return location;
  const auto& waypoints = map.waypoints();
  int nearest = 0;
  for (int i = 1; i < static_cast<int>(waypoints.size()); ++i) {
    if (euclidean(waypoints[i].point, point) < euclidean(waypoints[nearest].point, point)) {
      nearest = i;
    }
  }
  const double off = euclidean(waypoints[nearest].point, point);
  if (off > kOnWaypoint) {
    field.fail(fmt::format(
        "({}, {}) is off the road map: with a map every place must be a waypoint (nearest: '{}' "
        "at ({}, {}), {:.3g} away)",
        point.x, point.y, waypoints[nearest].name, waypoints[nearest].point.x,
        waypoints[nearest].point.y, off));
  }
  location.waypoint = nearest;
  location.name = waypoints[nearest].name;
  return location;
}

std::map<std::string, Location> read_locations(const YamlField& field, const Map& map) {
  std::map<std::string, Location> named;
  for (const auto& [name, value] : field.entries()) {
    if (name.empty()) value.fail("a location name must not be empty");
    Location location;
    if (value.is_sequence()) {
      location = locate_point(value, read_point(value), map);
    } else if (value.is_scalar() && map.is_road_map()) {
      const int w = map.find_waypoint(value.text());
      if (w < 0) value.fail("unknown waypoint '" + value.text() + "'");
      location = {"", map.waypoints()[w].point, w};
    } else {
      value.fail(map.is_road_map() ? "expected [x, y] or a waypoint name" : "expected [x, y]");
    }
    const int same_name = map.find_waypoint(name);
    if (same_name >= 0 && same_name != location.waypoint) {
      value.fail("location '" + name + "' has the name of another waypoint");
    }
    location.name = name;
    named.emplace(name, location);
  }
  return named;
}

std::string file_stem(const std::string& file_name) {
  const std::string stem = std::filesystem::path(file_name).stem().string();
  return stem.empty() ? "scenario" : stem;
}

}  // namespace

Robot read_robot(const YamlField& field, const PlaceBook& places) {
  field.expect_keys({"name", "type", "capabilities", "position", "speed", "reach"});
  Robot robot;
  robot.name = read_name(field.require("name"));
  if (auto type = field.find("type")) robot.type = type->text();
  const YamlField capabilities = field.require("capabilities");
  for (const auto& [capability, suitability] : capabilities.entries()) {
    if (capability.empty()) suitability.fail("a capability name must not be empty");
    const double c = suitability.number();
    if (!(c > 0 && c <= 1))
      suitability.fail(fmt::format("suitability must be in (0, 1], got {}", c));
    robot.capabilities.emplace(capability, c);
  }
  if (robot.capabilities.empty()) capabilities.fail("a robot needs at least one capability");
  robot.start = read_place(field.require("position"), places);
  if (auto speed = field.find("speed")) {
    robot.speed = speed->number();
    if (robot.speed < 0) speed->fail(fmt::format("speed must be >= 0, got {}", robot.speed));
  }
  if (auto reach = field.find("reach")) {
    robot.reach = reach->number();
    if (robot.reach < 0) reach->fail(fmt::format("reach must be >= 0, got {}", robot.reach));
  }
  return robot;
}

Location read_place(const YamlField& field, const PlaceBook& places) {
  if (field.is_sequence()) return locate_point(field, read_point(field), *places.map);
  if (!field.is_scalar()) field.fail("expected [x, y] or the name of a location");
  const std::string name = field.text();
  if (auto it = places.named.find(name); it != places.named.end()) return it->second;
  if (const int w = places.map->find_waypoint(name); w >= 0) {
    return {name, places.map->waypoints()[w].point, w};
  }
  std::string known;
  for (const auto& [n, location] : places.named) known += (known.empty() ? "" : ", ") + n;
  field.fail("unknown location '" + name + "'" +
             (known.empty() ? std::string(" (the scenario defines no locations)")
                            : " (known: " + known + ")"));
}

Scenario read_scenario_parts(const YamlField& root, const std::string& file_name,
                             PlanningScenario* planning, bool tasks_optional) {
  // An empty document has no position of its own: point at its start.
  if (root.is_null())
    throw ScenarioError(root.source().locate(YAML::Mark()), "the scenario is empty");
  root.expect_keys({"name", "description", "seed", "start", "time_limit", "auction", "map",
                    "locations", "robots", "tasks", "pddl", "events", "failures"});
  const auto pddl_section = root.find("pddl");
  if (pddl_section && planning == nullptr) {
    pddl_section->fail(
        "this scenario plans its tasks from PDDL: use `fleetplan run` (dispatch "
        "and compare take tasks with action lists)");
  }
  Scenario scenario;
  scenario.source_file = file_name;
  scenario.name = file_stem(file_name);
  if (auto name = root.find("name")) scenario.name = read_name(*name);
  if (auto description = root.find("description")) scenario.description = description->text();
  if (auto seed = root.find("seed")) {
    const std::int64_t value = seed->integer();
    if (value < 0) seed->fail(fmt::format("seed must be >= 0, got {}", value));
    scenario.seed = static_cast<std::uint64_t>(value);
  }
  double start_clock = 0;
  if (auto start = root.find("start")) {
    const auto clock = parse_clock_time(start->text());
    if (!clock) start->fail("expected a clock time \"HH:MM\", got '" + start->text() + "'");
    start_clock = *clock;
  }
  if (auto limit = root.find("time_limit")) {
    scenario.time_limit = limit->number();
    if (scenario.time_limit <= 0) {
      limit->fail(fmt::format("time_limit must be > 0 minutes, got {}", scenario.time_limit));
    }
  }
  if (auto auction = root.find("auction")) {
    auction->expect_keys({"epsilon"});
    if (auto epsilon = auction->find("epsilon")) {
      scenario.auction.epsilon = epsilon->number();
      if (scenario.auction.epsilon <= 0) {
        epsilon->fail(fmt::format("epsilon must be > 0, got {}", scenario.auction.epsilon));
      }
    }
  }
  if (auto map = root.find("map")) scenario.map = read_map(*map);

  PlaceBook places;
  places.map = &scenario.map;
  if (auto locations = root.find("locations")) {
    places.named = read_locations(*locations, scenario.map);
  }

  const YamlField robots = root.require("robots");
  std::set<std::string> robot_names;
  for (const YamlField& item : robots.items()) {
    Robot robot = read_robot(item, places);
    if (!robot_names.insert(robot.name).second) {
      item.require("name").fail("duplicate robot name '" + robot.name + "'");
    }
    scenario.robots.push_back(std::move(robot));
  }
  if (scenario.robots.empty()) robots.fail("a scenario needs at least one robot");
  if (auto events = root.find("events")) {
    scenario.events =
        read_fleet_events(*events, scenario.robots, start_clock, &scenario.action_failures);
  }
  if (auto failures = root.find("failures")) {
    for (const auto& [capability, value] : failures->entries()) {
      const double p = value.number();
      if (!(p >= 0 && p < 1)) value.fail(fmt::format("a failure probability is in [0, 1), got {}", p));
      scenario.failure_probability[capability] = p;
    }
  }

  if (pddl_section)
    read_pddl_section(*pddl_section, file_name, places, root, scenario.robots, *planning);

  const std::optional<YamlField> tasks =
      tasks_optional ? root.find("tasks") : std::optional<YamlField>(root.require("tasks"));
  std::set<std::string> task_ids;
  std::map<std::string, PddlTaskFields> pddl_tasks;
  for (const YamlField& item : tasks ? tasks->items() : std::vector<YamlField>{}) {
    PddlTaskFields pddl;
    Task task = read_task(item, places, start_clock, pddl_section ? &pddl : nullptr);
    if (!task_ids.insert(task.id).second) {
      item.require("id").fail("duplicate task id '" + task.id + "'");
    }
    if (pddl.present()) pddl_tasks.emplace(task.id, std::move(pddl));
    scenario.tasks.push_back(std::move(task));
  }
  if (scenario.tasks.empty() && !tasks_optional) tasks->fail("a scenario needs at least one task");
  // Action failures name a task, and (for a task given as actions) one of its actions.
  if (auto events = root.find("events")) {
    for (const YamlField& item : events->items()) {
      if (!item.find("kind") || item.require("kind").text() != "action_failed") continue;
      const YamlField task_field = item.require("task");
      const auto task = std::find_if(scenario.tasks.begin(), scenario.tasks.end(),
                                     [&](const Task& t) { return t.id == task_field.text(); });
      if (task == scenario.tasks.end()) task_field.fail("unknown task '" + task_field.text() + "'");
      if (pddl_tasks.count(task->id)) continue;  // its actions are known once it is planned
      const YamlField action = item.require("action");
      const auto& actions = task->graph.actions;
      if (std::none_of(actions.begin(), actions.end(),
                       [&](const Action& a) { return a.name == action.text(); })) {
        action.fail(fmt::format("task {} has no action '{}'", task->id, action.text()));
      }
    }
  }
  std::stable_sort(scenario.tasks.begin(), scenario.tasks.end(),
                   [](const Task& a, const Task& b) { return a.release < b.release; });
  if (planning != nullptr) {
    for (const Task& task : scenario.tasks) {
      if (auto it = pddl_tasks.find(task.id); it != pddl_tasks.end()) {
        planning->requests.push_back(read_pddl_task(task, it->second, *planning));
      }
    }
  }
  return scenario;
}

Scenario read_scenario(std::string_view text, const std::string& file_name) {
  return read_scenario_parts(parse_yaml(text, file_name), file_name, nullptr);
}

PlanningScenario read_planning_scenario(std::string_view text, const std::string& file_name,
                                        bool tasks_optional) {
  PlanningScenario planning;
  planning.scenario =
      read_scenario_parts(parse_yaml(text, file_name), file_name, &planning, tasks_optional);
  return planning;
}

namespace {

std::string read_scenario_text(const std::string& path) {
  return planner::read_text_file(path, "scenario");
}

}  // namespace

Scenario read_scenario_file(const std::string& path) {
  return read_scenario(read_scenario_text(path), path);
}

PlanningScenario read_planning_scenario_file(const std::string& path) {
  return read_planning_scenario(read_scenario_text(path), path);
}

}  // namespace fleetplan::dispatcher
