#include "dispatcher/live/fleet_reader.h"

#include <fmt/format.h>

#include <set>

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

Fleet read_fleet(std::string_view text, const std::string& file_name) {
  const YamlField root = parse_yaml(text, file_name);
  if (root.is_null()) throw ScenarioError(root.source().locate(YAML::Mark()), "the file is empty");
  Fleet fleet;
  if (root.is_map() && root.find("pddl")) {
    // Its PDDL tasks are planned by the session (LiveSession), at their release.
    auto planning = std::make_shared<PlanningScenario>(
        read_planning_scenario(text, file_name, /*tasks_optional=*/true));
    fleet.scenario = planning->scenario;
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
      Robot robot = read_robot(item, book);
      if (!names.insert(robot.name).second) {
        item.require("name").fail("duplicate robot name '" + robot.name + "'");
      }
      scenario.robots.push_back(std::move(robot));
    }
  }
  return fleet;
}

Fleet read_fleet_file(const std::string& path) {
  return read_fleet(planner::read_text_file(path, "fleet file"), path);
}

}  // namespace fleetplan::dispatcher
