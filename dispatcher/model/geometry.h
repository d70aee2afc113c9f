// Positions and the map robots move on.
//
// docs/method.md, "Decisions": robots move in straight lines at `speed` units per minute (Euclidean
// distance) unless the scenario gives a waypoint road map; then they move along shortest paths
// of the road map (Boost.Graph, see road_map.h) and every location must be a waypoint.
#pragma once

#include <string>

namespace fleetplan::dispatcher {

struct Point {
  double x = 0;
  double y = 0;
  bool operator==(const Point&) const = default;
};

double euclidean(const Point& a, const Point& b);

// A place an action happens or a robot stands. `waypoint` indexes the road map's waypoints
// (-1 when the scenario has no road map).
struct Location {
  std::string name;  // waypoint or label; may be empty for a bare coordinate
  Point point;
  int waypoint = -1;
};

}  // namespace fleetplan::dispatcher
