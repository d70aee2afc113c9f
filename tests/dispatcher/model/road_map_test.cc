#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dispatcher/model/road_map.h"

namespace fleetplan::dispatcher {
namespace {

Location at(const Map& map, const std::string& name) {
  Location location;
  location.name = name;
  location.waypoint = map.find_waypoint(name);
  if (location.waypoint >= 0) location.point = map.waypoints()[location.waypoint].point;
  return location;
}

TEST(MapTest, EuclideanByDefault) {
  const Map map;
  EXPECT_FALSE(map.is_road_map());
  EXPECT_DOUBLE_EQ(map.distance(Location{"", {0, 0}, -1}, Location{"", {3, 4}, -1}), 5.0);
}

// A square a-b-c-d with side 1 and the diagonal a-c given a length of 5 (longer than going
// round): the shortest path a->c is a-b-c = 2, not the straight line sqrt(2) nor the edge 5.
TEST(MapTest, RoadMapUsesShortestPaths) {
  const Map map({{"a", {0, 0}}, {"b", {1, 0}}, {"c", {1, 1}}, {"d", {0, 1}}, {"island", {9, 9}}},
                {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2, 5.0}});
  ASSERT_TRUE(map.is_road_map());
  EXPECT_DOUBLE_EQ(map.distance(at(map, "a"), at(map, "c")), 2.0);
  EXPECT_DOUBLE_EQ(map.distance(at(map, "c"), at(map, "a")), 2.0);  // undirected
  EXPECT_DOUBLE_EQ(map.distance(at(map, "b"), at(map, "d")), 2.0);
  EXPECT_DOUBLE_EQ(map.distance(at(map, "a"), at(map, "a")), 0.0);
  EXPECT_TRUE(std::isinf(map.distance(at(map, "a"), at(map, "island"))));
}

TEST(MapTest, LocationsMayNameTheirWaypoint) {
  const Map map({{"a", {0, 0}}, {"b", {0, 3}}}, {{0, 1}});
  Location by_name;
  by_name.name = "b";  // waypoint index left at -1
  EXPECT_DOUBLE_EQ(map.distance(at(map, "a"), by_name), 3.0);
  EXPECT_EQ(map.find_waypoint("nowhere"), -1);
  EXPECT_THROW(map.distance(at(map, "a"), Location{"nowhere", {1, 1}, -1}), std::invalid_argument);
}

TEST(MapTest, BadEdgeIndexIsRejected) {
  EXPECT_THROW(Map({{"a", {0, 0}}}, {{0, 1}}), std::invalid_argument);
  EXPECT_THROW(Map({{"a", {0, 0}}}, {{-1, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace fleetplan::dispatcher
