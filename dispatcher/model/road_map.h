// The map: Euclidean plane, or a road map of waypoints and edges.
//
// On a road map, distance and travel follow shortest paths (Dijkstra, Boost.Graph); all-pairs
// distances between waypoints are computed once when the map is built (road maps here have at
// most a few thousand waypoints).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "dispatcher/model/geometry.h"

namespace fleetplan::dispatcher {

struct Waypoint {
  std::string name;
  Point point;
};

struct RoadEdge {
  int from = 0;
  int to = 0;
  double length = -1;  // < 0: the Euclidean length of the segment
};

class Map {
 public:
  Map() = default;  // the Euclidean plane
  // A road map; edges are undirected. Throws std::invalid_argument on bad indices.
  Map(std::vector<Waypoint> waypoints, std::vector<RoadEdge> edges);

  bool is_road_map() const { return !waypoints_.empty(); }
  const std::vector<Waypoint>& waypoints() const { return waypoints_; }
  int find_waypoint(const std::string& name) const;  // -1 if absent

  // Travel distance between two locations; +infinity when the road map does not connect them.
  // Inline for the plane: rounds measure every robot against every action on offer.
  double distance(const Location& a, const Location& b) const {
    return is_road_map() ? road_distance(a, b) : euclidean(a.point, b.point);
  }

 private:
  double road_distance(const Location& a, const Location& b) const;

  std::vector<Waypoint> waypoints_;
  Eigen::MatrixXd distances_;  // all pairs, road maps only
};

}  // namespace fleetplan::dispatcher
