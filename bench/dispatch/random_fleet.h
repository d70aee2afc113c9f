// Random fleets and task streams for the dispatch benchmark.
//
// A square map whose side grows with the fleet (constant density), mobile robots (move, some
// also pick) and fixed arms at stations; tasks are a pick then a move depending on it (half
// the picks at a station, within an arm's reach) or a single move; 10 % emergencies. Releases
// follow a Poisson stream whose rate keeps the fleet at about `load` of its capacity, so the
// pool of waiting actions stays bounded as in a real deployment.
#pragma once

#include <cstdint>

#include "dispatcher/model/scenario.h"
#include "dispatcher/policies/policy.h"

namespace fleetplan::dispatcher::bench {

struct RandomFleetOptions {
  int robots = 50;
  int tasks = 1000;
  double load = 0.7;
  std::uint64_t seed = 1;
};

Scenario random_fleet(const RandomFleetOptions& options);

// Values of eq. 9 for one round: `robots` random robots against `actions` random actions,
// every robot capable of every action. side <= 0: the map of random_fleet() for that many
// robots (most pairs too far to be worth anything, as in a large fleet); a small side (e.g. 50)
// makes every value positive, the hardest case for the auction.
Eigen::MatrixXd random_round_values(int robots, int actions, std::uint64_t seed, double side = 0);

// A whole round problem with the times the default auction values (policies/timed_values.h) on
// the map of random_fleet(): robots free now (a few waiting at held work) and a fifth busy ones
// (prospective rows, free within 15 minutes); a quarter of the actions not ready for up to 10
// minutes, durations of about 5 minutes, tails up to 10, deadlines 10-60 minutes ahead on half of
// them, 10 % emergencies; every robot capable of every action. Time of the round: 100.
RoundProblem random_timed_round(int robots, int actions, std::uint64_t seed);

}  // namespace fleetplan::dispatcher::bench
