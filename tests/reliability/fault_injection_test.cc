// Fault injection: random scenarios (seeded) x every policy, each with random robot faults,
// recoveries, leaves and late joins at random times - while robots travel, wait, execute or
// hold preempted work. Every run must keep the invariants (check_invariants: nobody works while
// out of service, no action held twice, binding groups whole, done actions executed for exactly
// their duration), lose no action (each done, or not done with a reason), and be deterministic.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cstdio>
#include <map>
#include <random>

#include "tests/dispatcher/sim/random_scenarios.h"

namespace fleetplan::dispatcher {
namespace {

using namespace testing;

constexpr int kScenarios = 500;

struct RandomRun {
  Scenario scenario;
  int faults = 0;
};

// A random scenario (tests/dispatcher/sim/random_scenarios.h), then each robot lives a random
// life: fail/recover cycles, a leave (and maybe a join again), or a late first join.
RandomRun random_run(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  RandomRun out;
  Scenario& s = out.scenario;
  double release = 0;
  s = random_scenario(
      rng, "faults-" + std::to_string(seed),
      RandomScenarioOptions{
          .max_robots = 6, .max_tasks = 10, .max_duration = 6, .emergency_one_in = 4},
      &release);

  const double horizon = release + 20;
  for (const Robot& robot : s.robots) {
    double time = 0;
    auto later = [&](double most) {
      time += uniform(0, most);
      return time;
    };
    switch (integer(0, 4)) {
      case 0:  // faultless
        break;
      case 1:  // joins late, then maybe fails
        s.events.push_back({later(horizon / 2), robot.name, FleetEventKind::kJoin, ""});
        if (integer(0, 1)) {
          s.events.push_back({later(horizon / 2), robot.name, FleetEventKind::kFail, "late fault"});
          ++out.faults;
        }
        break;
      case 2:  // leaves, maybe joins again
        s.events.push_back({later(horizon), robot.name, FleetEventKind::kLeave, "shift over"});
        if (integer(0, 1))
          s.events.push_back({later(horizon / 2), robot.name, FleetEventKind::kJoin, ""});
        break;
      default: {  // fail / recover cycles; the last failure may be for good
        const int cycles = integer(1, 3);
        for (int c = 0; c < cycles; ++c) {
          s.events.push_back({later(horizon / 2), robot.name, FleetEventKind::kFail, "fault"});
          ++out.faults;
          if (c + 1 < cycles || integer(0, 2) > 0)
            s.events.push_back({later(horizon / 4), robot.name, FleetEventKind::kRecover, ""});
        }
      }
    }
  }
  return out;
}

// The parts of a run that must not change between two runs of the same scenario.
std::string fingerprint(const SimulationResult& result) {
  std::string text;
  for (const Event& e : result.events) {
    text += fmt::format("{:.9f} {} {} {}/{} {}\n", e.time, to_string(e.kind), e.robot, e.task,
                        e.action, e.detail);
  }
  for (const Segment& s : result.segments) {
    text += fmt::format("{} {} {:.9f} {:.9f}\n", s.robot, to_string(s.kind), s.start, s.end);
  }
  return text;
}

class FaultInjection : public ::testing::TestWithParam<std::string> {};

TEST_P(FaultInjection, NothingIsLostAndTheInvariantsHold) {
  int runs = 0, faults = 0, actions = 0, done = 0, lost = 0, resumed = 0, restarted = 0;
  std::map<std::string, int> reasons;  // why actions were not done, by the reason's first words
  for (std::uint64_t seed = 1; seed <= kScenarios; ++seed) {
    const RandomRun random = random_run(seed);
    const Scenario& scenario = random.scenario;
    const SimulationResult result = run(scenario, GetParam());
    ++runs;
    faults += result.metrics.robot_faults;
    const std::vector<std::string> problems = check_invariants(scenario, result);
    ASSERT_TRUE(problems.empty()) << scenario.name << ": " << problems.front();
    std::size_t expected = 0;
    for (const Task& t : scenario.tasks) expected += t.graph.actions.size();
    ASSERT_EQ(result.actions.size(), expected) << scenario.name;
    for (const ActionOutcome& a : result.actions) {
      ++actions;
      done += a.done;
      if (!a.done && a.reason.empty()) ++lost;
      if (!a.done) ++reasons[a.reason.substr(0, a.reason.find_first_of("(:0123456789"))];
    }
    resumed += count_events(result, EventKind::kResumed);
    for (const Segment& s : result.segments) restarted += s.kind == SegmentKind::kAborted;
    // Deterministic: a second run gives the same events and bars (every 5th seed, for time).
    if (seed % 5 == 0) {
      ASSERT_EQ(fingerprint(run(scenario, GetParam())), fingerprint(result)) << scenario.name;
    }
  }
  EXPECT_EQ(lost, 0);
  EXPECT_GT(faults, kScenarios / 2) << "the generator should inject faults in most scenarios";
  EXPECT_GT(restarted, 0);
  EXPECT_GT(resumed, 0);
  EXPECT_GT(done, actions / 2) << done << " of " << actions;
  RecordProperty("scenarios", runs);
  RecordProperty("robot_faults", faults);
  RecordProperty("lost_actions", lost);
  std::printf(
      "[ %s ] %d fault-injection scenarios ran with %d lost actions: %d robot faults, %d of %d "
      "actions done, %d resumes, %d aborted bars\n",
      GetParam().c_str(), runs, lost, faults, done, actions, resumed, restarted);
  for (const auto& [reason, count] : reasons)
    std::printf("  %5d not done: %s\n", count, reason.c_str());
}

INSTANTIATE_TEST_SUITE_P(Policies, FaultInjection,
                         ::testing::Values("auction", "auction-paper", "greedy", "optimal-round"), policy_test_name);

}  // namespace
}  // namespace fleetplan::dispatcher
