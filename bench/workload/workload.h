// Random dynamic workloads for comparing allocation policies (bench_workload, README.md here).
//
// A family is a set of knobs; make_workload(family, seed) draws one scenario from it. The named
// families of workload_families() vary one knob each from a common base (16-24 robots, 10 tasks
// per robot, a 60 x 60 Euclidean map, load 0.7, 15 % emergencies, deadlines 20-60 minutes after
// release).
//
// Decisions:
// - Deterministic per (family, seed) on every platform: the random numbers come from
//   std::mt19937_64 (its output is fixed by the standard) turned into uniform and exponential
//   draws here, not by the <random> distributions, whose algorithms each standard library picks
//   itself. The family's name is mixed into the seed, so seed 1 of two families differ.
// - The fleet: fixed arms (`pick`, speed 0, reach side / 20, at stations), mobile robots
//   (`carry`; half of them, and always the first, also `move`) and humanoids (`pick`, `carry`,
//   `inspect`; slower, lower suitability). Speeds are scaled to the map: a mobile robot crosses
//   the map's side in 5-10 minutes, a humanoid in 10-15, whatever the side.
// - Tasks: mostly pick-then-carry - `pick` at a station (within an arm's reach) or, when the
//   fleet has humanoids, anywhere; then `load` at the pick's place and `unload` at a destination,
//   one binding group (one carrier does both), edges pick -> load -> unload. The rest are single
//   actions: `move` to a place, or `inspect` one (only with humanoids). Durations are a few
//   minutes. Every task is feasible: a kind of task or a pick place is drawn only among those the
//   fleet can do (the tests check it), and the road map is connected.
// - Task::price_base stays at its default (10) on purpose: with eq. 9 a far action is worth less
//   than nothing to every robot, which is what the benchmark is about.
// - Load: releases are a Poisson stream of rate load * capacity, where capacity is the number
//   of tasks per minute the moving robots (mobiles and humanoids) could serve if every trip were
//   as long as the mean distance between two random places: per task, the moving robots' work is
//   the durations of the carry and single actions (and of the picks away from stations) plus one
//   mean trip per action (the carrier comes to the pick, then carries). Arms are not counted: a
//   station pick costs a carrier nothing. It is an estimate: a good dispatcher sends nearby
//   robots, so load 1.0 is heavy but not necessarily beyond capacity.
// - Road maps are warehouse grids: `road_lines` x `road_lines` waypoints; every row is a lane
//   (edges between neighbours), and columns are joined only by cross-aisles at every third
//   column and at the last one, so going between rows means a detour. Robots, stations and
//   action places are waypoints; a pick within an arm's reach is a waypoint within reach.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dispatcher/model/scenario.h"

namespace fleetplan::dispatcher::bench {

struct Interval {
  double min = 0;
  double max = 0;
};

// Shares of the fleet; normalised, rounded, then adjusted so that the fleet has a mobile robot
// (for `move` and carrying) and something that can pick (an arm or a humanoid).
struct RobotMix {
  double arms = 0.25;
  double mobiles = 0.5;
  double humanoids = 0.25;
};

struct WorkloadFamily {
  std::string name;
  std::string description;  // one line, for the README and the runner's tables
  int robots_min = 16;      // the fleet size is drawn per seed in [robots_min, robots_max]
  int robots_max = 24;
  Interval tasks_per_robot{10, 10};  // tasks = round(robots * a draw from this interval), >= 1
  double load = 0.7;                 // release rate relative to the fleet's capacity (see above)
  double emergency_fraction = 0.15;
  std::optional<Interval> deadline = Interval{20, 60};  // minutes after release; none: no deadlines
  double side = 60;                                     // the map is side x side
  bool road_map = false;
  int road_lines = 13;  // waypoints per side of the road map's grid
  RobotMix mix;
  double single_fraction = 0.2;   // share of single-action tasks (move, inspect)
  double station_fraction = 0.6;  // share of picks at an arm's station, when both kinds can pick
};

// The named families, the base first: light, heavy, few-emergencies, many-emergencies,
// tight-deadlines, loose-deadlines, small-map, large-map, road-map, large-road-map, small-fleet,
// large-fleet, tiny.
std::vector<WorkloadFamily> workload_families();
// The family of that name; throws std::invalid_argument naming the known ones.
WorkloadFamily find_workload_family(const std::string& name);

// One scenario of the family, deterministic per seed; tasks sorted by release, ids "t0", "t1",
// ... in release order; scenario.seed = seed.
Scenario make_workload(const WorkloadFamily& family, std::uint64_t seed);

// Why the task is infeasible for the scenario's fleet (empty: feasible): some action or binding
// group that no single robot can do, counting capabilities, fixed robots' reach and the road
// map's connectivity as the simulator does. For the tests and the runner's sanity check.
std::string infeasibility(const Scenario& scenario, const Task& task);

}  // namespace fleetplan::dispatcher::bench
