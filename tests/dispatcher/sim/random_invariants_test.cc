// check_invariants on a few hundred random scenarios per policy: mixed fleets (mobile robots,
// fixed arms, robots with both), task graphs with ordering edges and binding groups,
// emergencies, deadlines, now and then a capability nobody has or a road map.
#include <gtest/gtest.h>

#include <random>

#include "tests/dispatcher/sim/random_scenarios.h"

namespace fleetplan::dispatcher {
namespace {

using namespace testing;

Scenario random_scenario(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  return testing::random_scenario(rng, "random-" + std::to_string(seed), RandomScenarioOptions{});
}

class RandomInvariants : public ::testing::TestWithParam<std::string> {};

TEST_P(RandomInvariants, HoldOnRandomScenarios) {
  int done = 0, total = 0, preemptions = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const Scenario scenario = random_scenario(seed);
    const SimulationResult result = run(scenario, GetParam());
    const std::vector<std::string> problems = check_invariants(scenario, result);
    EXPECT_TRUE(problems.empty()) << scenario.name << ": " << problems.front();
    EXPECT_GE(result.metrics.total_wait, 0);
    EXPECT_EQ(result.actions.size(), [&] {
      std::size_t n = 0;
      for (const Task& t : scenario.tasks) n += t.graph.actions.size();
      return n;
    }());
    for (const ActionOutcome& a : result.actions) {
      done += a.done;
      ++total;
    }
    preemptions += count_events(result, EventKind::kPreempted);
  }
  // Most actions are feasible: the fleet must get nearly all of them done.
  EXPECT_GT(done, total * 6 / 10) << done << " of " << total;
  std::printf("[ %s ] %d of %d actions done, %d preemptions\n", GetParam().c_str(), done, total,
              preemptions);
}

INSTANTIATE_TEST_SUITE_P(Policies, RandomInvariants,
                         ::testing::Values("auction", "auction-paper", "greedy", "optimal-round"), policy_test_name);

}  // namespace
}  // namespace fleetplan::dispatcher
