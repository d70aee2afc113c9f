// How plan steps become dispatcher actions: the mapping a scenario gives (docs/end-to-end.md).
//
// A step (pick manipulator_1 can1 shelf dock) of schema `pick` becomes an action whose
//   - capability is the schema's mapped capability, by default the schema name itself;
//   - location is the place of one of its arguments: the schema's mapped location parameter
//     (`?to`), by default the first parameter whose type is one of `location_types` (or a
//     subtype); that object's place comes from `places` (the scenario's locations/waypoints);
//   - duration is the task's own duration for the schema, else the schema's mapped duration,
//     else `default_duration`;
//   - actor is its first argument whose object is of a robot type (`robot_types` or a subtype):
//     the placeholder robot (`mobile_1`) that does the step. Steps of one task with the same
//     actor form a binding group; the actor's type becomes the action's robot_type.
// A value: several plan instances read one mapping concurrently and nobody writes it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dispatcher/model/geometry.h"

namespace fleetplan::dispatcher {

struct SchemaMapping {
  std::string capability;          // empty: the schema's name
  std::string location_parameter;  // e.g. "?to"; empty: the first parameter of a location type
  std::optional<double> duration;  // minutes of execution
};

struct DecomposeMapping {
  std::map<std::string, SchemaMapping> schemas;  // by schema name, lower-case
  std::map<std::string, Location> places;        // PDDL object name (lower-case) -> place
  std::vector<std::string> location_types{"location", "waypoint"};
  std::vector<std::string> robot_types{"robot"};
  double default_duration = 1;
};

}  // namespace fleetplan::dispatcher
