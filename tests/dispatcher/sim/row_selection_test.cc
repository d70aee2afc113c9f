// The rows a round leaves out for the default auction (sim/row_selection.h) change nothing:
// random scenarios of fleets larger than an action's candidates run the same with and without
// the selection, and the selection does leave rows out.
#include "dispatcher/sim/row_selection.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "dispatcher/report/event_log.h"
#include "tests/dispatcher/sim/random_scenarios.h"

namespace fleetplan::dispatcher {
namespace {

using namespace testing;

// Everything a run decided, as text: its events and its Gantt bars.
std::string decisions(const SimulationResult& result) {
  std::ostringstream out;
  write_event_log(out, result);
  for (const Segment& s : result.segments) {
    out << s.robot << " " << static_cast<int>(s.kind) << " " << s.start << " " << s.end << " "
        << s.task << " " << s.action << "\n";
  }
  out << result.metrics.total_wait << " " << result.metrics.tasks_done << "\n";
  return out.str();
}

TEST(RowSelectionTest, RandomFleetsRunTheSameWithAndWithoutIt) {
  RandomScenarioOptions random;
  random.max_robots = 40;
  random.max_tasks = 30;
  int compared = 0;
  for (const double keep : {3.0, 16.0}) {
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
      std::mt19937_64 rng(seed);
      const Scenario scenario = random_scenario(rng, "selection-" + std::to_string(seed), random);
      SimulationOptions with, without;
      with.auction.candidates_per_action = without.auction.candidates_per_action = keep;
      without.auction.select_rows = false;
      ASSERT_EQ(decisions(simulate(scenario, with)), decisions(simulate(scenario, without)))
          << scenario.name << " (" << scenario.robots.size() << " robots), keep " << keep;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 120);
}

TEST(RowSelectionTest, FarRowsAreLeftOutAndEarlyOnesKept) {
  using sim_detail::SelectionAction;
  using sim_detail::SelectionRow;
  // 100 robots free now at x = 0, 1, ..., 99 (speed 1), one action at x = 0.
  std::vector<SelectionRow> rows(100);
  for (int i = 0; i < 100; ++i) {
    rows[i].from = {static_cast<double>(i), 0};
    rows[i].speed = 1;
    rows[i].plain = true;
  }
  Eigen::MatrixXd suitability = Eigen::MatrixXd::Ones(100, 2);
  std::vector<SelectionAction> actions(2);
  actions[0].at = {0, 0};  // ready now: the 4 nearest
  actions[1].at = {0, 0};
  actions[1].ready = 10;  // ready at 10: the rows 0..9 arrive early, 10 on time
  actions[1].duration = 1;
  const auto listed = sim_detail::select_rows(rows, actions, suitability, 4, nullptr);
  EXPECT_EQ(listed[0], (std::vector<int>{0, 1, 2, 3}));
  // Early: the 4 that wait least (6..9), and the deferral's robots (the first in order to
  // finish soonest among those that could leave after any moment: every early row finishes at
  // 11, so row 0, which may leave last); on time: 10..13.
  EXPECT_EQ(listed[1], (std::vector<int>{0, 6, 7, 8, 9, 10, 11, 12, 13}));
  // A row with held work, or not capable, is never beaten / never listed.
  rows[50].plain = false;
  suitability(3, 0) = 0;
  const auto again = sim_detail::select_rows(rows, actions, suitability, 4, nullptr);
  EXPECT_EQ(again[0], (std::vector<int>{0, 1, 2, 4, 50}));
}

}  // namespace
}  // namespace fleetplan::dispatcher
