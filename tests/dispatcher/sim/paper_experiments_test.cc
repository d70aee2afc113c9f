// The paper's two experiments (section 6) as Scenario values, with its qualitative outcomes.
//
// Experiment 1 (section 6.1, docs/method.md): TurtleBot2 #1 (-4,0), #2 (-6,1), UR5 #1 (0.5,1.8),
// UR5 #2 (-7.8,-1.5), the can at (1.2,1.8). Task 1 (normal, at 0): a TurtleBot drives to the
// conveyor (1.2,1.0) [to_conveyor, 0 min], UR5 picks the can onto it [pick, 6 min], the same
// TurtleBot carries it away [carry, 4 min, starting at the conveyor]; to_conveyor and carry are
// one binding group. Task 2 (emergency, at 6 while the pick runs): a TurtleBot drives to
// (-1,3) [go, 1 min]. Speed 1 unit/min, UR5 reach 1.5, price_base 20.
//
// Experiment 2 (section 6.2, table 2): 10x10 map, robots as docs/method.md reads them; releases are
// minutes after 09:00; two-action tasks are a pick then a move depending on it; tasks 3 and 5
// give one location and one duration, used for both actions. Reach 1.5, price_base 20 (so
// that eq. 9 is positive across the map), suitability 1. The paper gives no speed: 2.5 units/min
// for the mobile robots puts TurtleBot #1 at task 1's move, waiting, when task 2 arrives - the
// situation the paper describes. Other speeds are checked too (the auction must still wait less).
#include <gtest/gtest.h>

#include <cstdio>

#include "builders.h"

namespace fleetplan::dispatcher {
namespace {

using namespace testing;

Scenario experiment1() {
  Scenario scenario;
  scenario.name = "paper-experiment-1";
  scenario.robots = {mobile("turtlebot1", -4, 0), mobile("turtlebot2", -6, 1),
                     arm("ur5_1", 0.5, 1.8, 1.5), arm("ur5_2", -7.8, -1.5, 1.5)};
  scenario.tasks = {
      task("task1", 0,
           {act("to_conveyor", "move", 1.2, 1.0, 0, "turtlebot"), act("pick", "pick", 1.2, 1.8, 6),
            act("carry", "move", 1.2, 1.0, 4, "turtlebot")},
           {{0, 1}, {1, 2}}, false, 20),
      task("task2", 6, {act("go", "move", -1, 3, 1)}, {}, /*emergency=*/true, 20)};
  return scenario;
}

Scenario experiment2(double speed = 2.5) {
  Scenario scenario;
  scenario.name = "paper-experiment-2";
  scenario.robots = {mobile("turtlebot1", 7, 5, speed), mobile("turtlebot2", 4, 2, speed),
                     arm("ur5_1", 6, 10, 1.5), arm("ur5_2", 3, 1, 1.5),
                     mobile("fetch", 1, 8, speed, {{"move", 1.0}, {"pick", 1.0}})};
  auto pick_move = [](const std::string& id, double release, double px, double py, double pd,
                      double mx, double my, double md) {
    return task(id, release, {act("pick", "pick", px, py, pd), act("move", "move", mx, my, md)},
                {{0, 1}}, false, 20);
  };
  auto move = [](const std::string& id, double release, double x, double y, double d) {
    return task(id, release, {act("move", "move", x, y, d)}, {}, false, 20);
  };
  scenario.tasks = {pick_move("1", 1, 5, 10, 7, 6, 9, 4),
                    move("2", 3, 8, 10, 5),
                    pick_move("3", 3, 9, 8, 4, 9, 8, 4),
                    move("4", 4, 2, 7, 4),
                    pick_move("5", 6, 1, 4, 5, 1, 4, 5),
                    move("6", 7, 6, 4, 4),
                    move("7", 10, 10, 4, 5),
                    pick_move("8", 11, 4, 1, 7, 3, 2, 4),
                    move("9", 12, 7, 2, 7),
                    move("10", 12, 9, 1, 3)};
  return scenario;
}

TEST(PaperExperimentsTest, Experiment1EmergencyGoesToTheWaitingTurtleBot) {
  const Scenario scenario = experiment1();
  const SimulationResult greedy = run(scenario, "greedy");
  const SimulationResult auction = run(scenario, "auction");
  EXPECT_TRUE(check_invariants(scenario, greedy).empty());
  EXPECT_TRUE(check_invariants(scenario, auction).empty());
  // Both: TurtleBot #1 and UR5 #1 do task 1.
  for (const SimulationResult* result : {&greedy, &auction}) {
    EXPECT_EQ(outcome(*result, "task1", "to_conveyor").robot, "turtlebot1");
    EXPECT_EQ(outcome(*result, "task1", "pick").robot, "ur5_1");
    EXPECT_EQ(outcome(*result, "task1", "carry").robot, "turtlebot1");
    EXPECT_EQ(result->metrics.tasks_done, 2);
  }
  // Greedy: TurtleBot #1 is locked while it waits; #2 serves the emergency.
  EXPECT_EQ(outcome(greedy, "task2", "go").robot, "turtlebot2");
  // Auction: the waiting TurtleBot #1 is nearer, wins the emergency, comes back, finishes task 1.
  EXPECT_EQ(outcome(auction, "task2", "go").robot, "turtlebot1");
  EXPECT_GT(outcome(auction, "task1", "carry").start, outcome(auction, "task2", "go").end);
  EXPECT_LT(auction.metrics.emergency_response, greedy.metrics.emergency_response);
  EXPECT_LT(auction.metrics.total_wait, greedy.metrics.total_wait);
  std::printf(
      "[ experiment 1 ] emergency: greedy -> %s (response %.2f), auction -> %s (response "
      "%.2f); total wait greedy %.2f, auction %.2f\n",
      outcome(greedy, "task2", "go").robot.c_str(), greedy.metrics.emergency_response,
      outcome(auction, "task2", "go").robot.c_str(), auction.metrics.emergency_response,
      greedy.metrics.total_wait, auction.metrics.total_wait);
}

TEST(PaperExperimentsTest, Experiment2AuctionWaitsMuchLessThanGreedy) {
  const Scenario scenario = experiment2();
  const SimulationResult greedy = run(scenario, "greedy");
  const SimulationResult auction = run(scenario, "auction");
  const SimulationResult optimal = run(scenario, "optimal-round");
  for (const SimulationResult* result : {&greedy, &auction, &optimal}) {
    EXPECT_TRUE(check_invariants(scenario, *result).empty()) << result->policy;
    EXPECT_EQ(result->metrics.tasks_done, 10) << result->policy;
    std::printf(
        "[ experiment 2 ] %-13s total wait %6.2f  makespan %6.2f  mean completion %6.2f  "
        "busy_cv %.3f\n",
        result->policy.c_str(), result->metrics.total_wait, result->metrics.makespan,
        result->metrics.mean_completion, result->metrics.busy_cv);
  }
  // Paper: -80% total waiting time. Asserted: at least halved.
  EXPECT_LT(auction.metrics.total_wait, 0.5 * greedy.metrics.total_wait);
  // The paper's example: TurtleBot #1 waits at task 1's move when task 2 arrives; the auction
  // gives task 2 to it. Greedy cannot (it is locked) - it gives it to the nearest free robot,
  // the Fetch here (the paper names TurtleBot #2; with docs/method.md's coordinates the Fetch is
  // nearer to (8,10)).
  EXPECT_EQ(outcome(auction, "2", "move").robot, "turtlebot1");
  EXPECT_NE(outcome(greedy, "2", "move").robot, "turtlebot1");
  // The auction spreads work at least as evenly (paper: "more balanced").
  EXPECT_LE(auction.metrics.busy_cv, greedy.metrics.busy_cv + 0.05);
}

TEST(PaperExperimentsTest, Experiment2AuctionWaitsLessAtEverySpeed) {
  for (double speed : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0}) {
    const Scenario scenario = experiment2(speed);
    const SimulationResult greedy = run(scenario, "greedy");
    const SimulationResult auction = run(scenario, "auction");
    EXPECT_LT(auction.metrics.total_wait, greedy.metrics.total_wait) << "speed " << speed;
    std::printf("[ experiment 2, speed %.1f ] total wait greedy %6.2f auction %6.2f (%+.0f%%)\n",
                speed, greedy.metrics.total_wait, auction.metrics.total_wait,
                100 * (auction.metrics.total_wait / greedy.metrics.total_wait - 1));
  }
}

}  // namespace
}  // namespace fleetplan::dispatcher
