// Road map: all-pairs shortest paths, one Dijkstra run per waypoint (Boost.Graph).
//
// Dijkstra from every source costs O(V (E + V) log V); with a few thousand waypoints that is
// well under a second, and afterwards every distance query is one matrix look-up - the
// simulator asks for distances far more often than maps are built.
#include "dispatcher/model/road_map.h"

#include <fmt/format.h>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <limits>
#include <stdexcept>
#include <utility>

namespace fleetplan::dispatcher {
namespace {

using Graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                          boost::property<boost::edge_weight_t, double>>;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

Map::Map(std::vector<Waypoint> waypoints, std::vector<RoadEdge> edges)
    : waypoints_(std::move(waypoints)) {
  const int n = static_cast<int>(waypoints_.size());
  Graph graph(n);
  for (const RoadEdge& edge : edges) {
    if (edge.from < 0 || edge.from >= n || edge.to < 0 || edge.to >= n) {
      throw std::invalid_argument(fmt::format(
          "road edge {} - {}: waypoint index out of range (0..{})", edge.from, edge.to, n - 1));
    }
    const double length = edge.length >= 0
                              ? edge.length
                              : euclidean(waypoints_[edge.from].point, waypoints_[edge.to].point);
    boost::add_edge(edge.from, edge.to, length, graph);
  }
  distances_.setConstant(n, n, kInfinity);
  std::vector<double> dist(n);
  for (int source = 0; source < n; ++source) {
    boost::dijkstra_shortest_paths(
        graph, source,
        boost::distance_map(
            boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, graph)))
            .distance_inf(kInfinity));
    for (int target = 0; target < n; ++target) distances_(source, target) = dist[target];
  }
}

int Map::find_waypoint(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(waypoints_.size()); ++i) {
    if (waypoints_[i].name == name) return i;
  }
  return -1;
}

double Map::road_distance(const Location& a, const Location& b) const {
  // Readers resolve names to indices; a location built in code may carry only the name.
  const int from = a.waypoint >= 0 ? a.waypoint : find_waypoint(a.name);
  const int to = b.waypoint >= 0 ? b.waypoint : find_waypoint(b.name);
  const int n = static_cast<int>(waypoints_.size());
  if (from < 0 || to < 0 || from >= n || to >= n) {
    throw std::invalid_argument(
        fmt::format("location '{}' or '{}' is not a waypoint of the road map", a.name, b.name));
  }
  return distances_(from, to);
}

}  // namespace fleetplan::dispatcher
