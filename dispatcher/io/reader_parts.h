// Internal to the scenario reader: the pieces scenario_reader.cc and task_reader.cc share.
#pragma once

#include <map>
#include <string>

#include "dispatcher/io/yaml_field.h"
#include "dispatcher/model/road_map.h"
#include "dispatcher/model/robot.h"
#include "dispatcher/model/task.h"

namespace fleetplan::dispatcher {

// What a place in the file may name: a location of the `locations` section, or a waypoint.
struct PlaceBook {
  const Map* map = nullptr;
  std::map<std::string, Location> named;
};

// `[x, y]` or the name of a location or waypoint. On a road map the place must be a waypoint.
Location read_place(const YamlField& field, const PlaceBook& places);

Task read_task(const YamlField& field, const PlaceBook& places, double start_clock);

}  // namespace fleetplan::dispatcher
