// Small random scenarios for the clairvoyant optimum (bench_optimum and its tests).
//
// Decisions:
// - Deterministic per options on every platform: the numbers come from std::mt19937_64 (fixed
//   by the standard) turned into uniform draws here, not by <random>'s distributions.
// - The fleet: robot 0 is a mobile robot (`carry`), robot 1 a fixed arm (`pick`, speed 0, reach
//   side / 10, at a station) or a humanoid (`pick` and `carry`, slower), the rest any of the
//   three. So somebody can carry and somebody can pick. Speeds are scaled to the map: a mobile
//   robot crosses its side in 4-8 minutes, a humanoid in 8-12.
// - Tasks: mostly pick -> load -> unload, load and unload one binding group (one carrier does
//   both, at the pick's place and then at a destination); the rest single actions: a `carry`
//   at a place, or a `pick`. A pick is at an arm's station (within its reach) when the fleet has
//   arms - always if it has no humanoid, else with probability 0.6 - and anywhere otherwise.
//   Durations are 0.5-3 minutes; everything is rounded to 0.1 (so that ties occur, as in real
//   scenarios). Releases are uniform over [0, release_span], sorted; ids t0, t1, ... in release
//   order. Task::price_base is options.price_base (see there). No emergencies, deadlines or fleet
//   events: what the optimum models.
// - Road map: a 4 x 4 grid of waypoints; rows are lanes, columns joined only at the two ends
//   (so going between rows is a detour); every place and start is a waypoint.
#pragma once

#include <cstdint>

#include "dispatcher/model/scenario.h"

namespace fleetplan::dispatcher::bench {

struct SmallInstanceOptions {
  int robots = 3;
  int tasks = 6;
  bool road_map = false;
  double side = 20;          // the map is side x side
  double release_span = -1;  // < 0: 2 minutes per task
  double single_fraction = 0.3;
  // Task::price_base. Eq. 9's value is c * price_base - distance: with the default 10 a far
  // action is worth nothing to anybody and some policies leave it undone; 100 keeps every value
  // on this map positive, so every policy finishes every task and can be compared.
  double price_base = 100;
  std::uint64_t seed = 1;
};

Scenario small_instance(const SmallInstanceOptions& options);

}  // namespace fleetplan::dispatcher::bench
