#include "dispatcher/live/fleet_reader.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "dispatcher/decompose/plan_scenario.h"
#include "dispatcher/io/scenario_error.h"
#include "dispatcher/io/scenario_reader.h"

namespace fleetplan::dispatcher {

namespace {

// [x, y] or a waypoint's name; the scenario reader has checked these already when the file
// is a scenario, so this only keeps the names.
std::map<std::string, Location> read_places(const YamlField& field, const Map& map) {
  std::map<std::string, Location> places;
  PlaceBook book;
  book.map = &map;
  for (const auto& [name, value] : field.entries()) {
    Location location = read_place(value, book);
    location.name = name;
    places.emplace(name, location);
  }
  return places;
}

}  // namespace

Robot read_robot_field(const YamlField& field, const PlaceBook& places) {
  // The scenario reader's rules for a robot (io/scenario_reader.cc), repeated here because
  // that reader keeps its robot reader to itself.
  field.expect_keys({"name", "type", "capabilities", "position", "speed", "reach"});
  Robot robot;
  const YamlField name = field.require("name");
  robot.name = name.text();
  if (robot.name.empty()) name.fail("a name must not be empty");
  if (auto type = field.find("type")) robot.type = type->text();
  const YamlField capabilities = field.require("capabilities");
  for (const auto& [capability, suitability] : capabilities.entries()) {
    if (capability.empty()) suitability.fail("a capability name must not be empty");
    const double c = suitability.number();
    if (!(c > 0 && c <= 1)) {
      suitability.fail(fmt::format("suitability must be in (0, 1], got {}", c));
    }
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

Fleet read_fleet(std::string_view text, const std::string& file_name) {
  const YamlField root = parse_yaml(text, file_name);
  if (root.is_null()) throw ScenarioError(root.source().locate(YAML::Mark()), "the file is empty");
  Fleet fleet;
  if (root.is_map() && root.find("pddl")) {
    auto planning = std::make_shared<PlanningScenario>(read_planning_scenario(text, file_name));
    const PlannedScenario planned = plan_scenario(planning->scenario, planning->requests,
                                                  planning->mapping, planning->planner_threads);
    for (const PlannedTask& task : planned.tasks) {
      if (task.ok) {
        spdlog::info("task {}: {} steps planned in {:.3f}s", task.task_id, task.plan.size(),
                     task.planning_seconds);
      } else {
        spdlog::warn("task {} not planned ({}): {}", task.task_id, to_string(task.failure),
                     task.error);
      }
    }
    fleet.scenario = planned.scenario;
    if (auto locations = root.find("locations")) {
      fleet.places = read_places(*locations, fleet.scenario.map);
    }
    fleet.planning = std::move(planning);
    return fleet;
  }
  if (root.is_map() && root.find("tasks")) {
    fleet.scenario = read_scenario(text, file_name);
    if (auto locations = root.find("locations")) {
      fleet.places = read_places(*locations, fleet.scenario.map);
    }
    return fleet;
  }
  root.expect_keys({"name", "description", "auction", "locations", "robots"});
  Scenario& scenario = fleet.scenario;
  scenario.source_file = file_name;
  scenario.name = "live";
  if (auto name = root.find("name")) scenario.name = name->text();
  if (auto description = root.find("description")) scenario.description = description->text();
  if (auto auction = root.find("auction")) {
    auction->expect_keys({"epsilon"});
    if (auto epsilon = auction->find("epsilon")) {
      scenario.auction.epsilon = epsilon->number();
      if (scenario.auction.epsilon <= 0) {
        epsilon->fail(fmt::format("epsilon must be > 0, got {}", scenario.auction.epsilon));
      }
    }
  }
  if (auto locations = root.find("locations")) {
    fleet.places = read_places(*locations, scenario.map);
  }
  PlaceBook book{&scenario.map, fleet.places};
  std::set<std::string> names;
  if (auto robots = root.find("robots")) {
    for (const YamlField& item : robots->items()) {
      Robot robot = read_robot_field(item, book);
      if (!names.insert(robot.name).second) {
        item.require("name").fail("duplicate robot name '" + robot.name + "'");
      }
      scenario.robots.push_back(std::move(robot));
    }
  }
  return fleet;
}

Fleet read_fleet_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw planner::FileError({path, 0, 0, ""},
                             "cannot read fleet file '" + path + "': " + std::strerror(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return read_fleet(text.str(), path);
}

}  // namespace fleetplan::dispatcher
