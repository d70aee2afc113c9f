// Positions and the map robots move on.
//
// docs/method.md, "Decisions": robots move in straight lines at `speed` units per minute (Euclidean
// distance) unless the scenario gives a waypoint road map; then they move along shortest paths
// of the road map (Boost.Graph, see road_map.h) and every location must be a waypoint.
#pragma once

#include <cmath>
#include <string>

namespace fleetplan::dispatcher {

struct Point {
  double x = 0;
  double y = 0;
  bool operator==(const Point&) const = default;
};

// sqrt of the sum of squares, not std::hypot: coordinates are at most 1e12 (the readers' bound),
// so the squares cannot overflow, and std::hypot's care for that cost a third of a live
// session's time at 1000 robots (bench_live --load).
inline double euclidean(const Point& a, const Point& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

// A place an action happens or a robot stands. `waypoint` indexes the road map's waypoints
// (-1 when the scenario has no road map).
struct Location {
  std::string name;  // waypoint or label; may be empty for a bare coordinate
  Point point;
  int waypoint = -1;
};

}  // namespace fleetplan::dispatcher
