// The default auction's values (policies/timed_values.h): what they reward, that every allowed
// pair is worth taking whatever the units, and that the auction on them is within rows * epsilon
// of the Hungarian optimum of the same values.
#include "dispatcher/policies/timed_values.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "bench/dispatch/random_fleet.h"
#include "dispatcher/policies/auction_round.h"
#include "dispatcher/policies/hungarian.h"
#include "dispatcher/policies/scaled_auction.h"

namespace fleetplan::dispatcher {
namespace {

// One action at time 0 on a plain map, robots free now; arrival = distance (speed 1).
RoundProblem round_with(const std::vector<double>& arrivals, double duration = 1) {
  RoundProblem problem;
  problem.epsilon = 0.01;
  OfferedAction action;
  action.id = 0;
  problem.actions = {action};
  const int n = static_cast<int>(arrivals.size());
  for (int i = 0; i < n; ++i) {
    Candidate robot;
    robot.robot = i;
    problem.robots.push_back(robot);
  }
  problem.suitability = Eigen::MatrixXd::Constant(n, 1, 0.5);
  problem.distance = Eigen::Map<const Eigen::VectorXd>(arrivals.data(), n);
  problem.arrival = problem.distance;
  problem.span = Eigen::MatrixXd::Constant(n, 1, duration);
  problem.delay = Eigen::MatrixXd::Zero(n, 1);
  return problem;
}

// The lone robot 50 units from its task (c * price_base - d < 0 in eq. 9): worth taking,
// and at any scale of the map.
TEST(TimedValuesTest, AFarActionIsWorthTakingAtAnyScale) {
  for (const double far : {50.0, 5e3, 5e6}) {
    const RoundProblem problem = round_with({far});
    const TimedValues timed = timed_values(problem);
    EXPECT_GT(timed.values()(0, 0), 0) << far;
    EXPECT_EQ(make_auction_policy()->allocate(problem).robot_of_action, std::vector<int>{0});
  }
}

// Absurd durations (1e300 minutes) leave the values finite: the action is still taken.
TEST(TimedValuesTest, HugeDurationsKeepTheValuesFinite) {
  const RoundProblem problem = round_with({1, 2}, 1e300);
  const TimedValues timed = timed_values(problem);
  EXPECT_TRUE(std::isfinite(timed.values()(0, 0)));
  EXPECT_GT(timed.values()(0, 0), 0);
  EXPECT_NE(make_auction_policy()->allocate(problem).robot_of_action[0], -1);
}

// The value counts minutes: the robot that can finish first wins, and the gap between two
// robots is the minutes saved.
TEST(TimedValuesTest, TheRobotThatFinishesFirstWins) {
  const RoundProblem problem = round_with({7, 3, 5});
  const TimedValues timed = timed_values(problem);
  EXPECT_NEAR(timed.values()(1, 0) - timed.values()(2, 0), 2, 1e-9);
  EXPECT_EQ(make_auction_policy()->allocate(problem).robot_of_action, std::vector<int>{1});
}

// Each action keeps its best candidates_per_action rows; of rows tied with the last of them, the
// first in order - up to that many in all (it once kept one of the tied rows only), and the
// listed rows only when the simulator lists them.
TEST(TimedValuesTest, TheCandidateCutFillsUpWithTiedRows) {
  TimedValueOptions options;
  options.candidates_per_action = 3;
  RoundProblem problem = round_with({2, 5, 5, 1, 5, 5, 9});
  const auto kept = [&] {
    const TimedValues timed = timed_values(problem, options);
    std::vector<int> rows;
    for (int i = 0; i < timed.rows; ++i) {
      if (timed.values()(i, 0) > -std::numeric_limits<double>::infinity()) rows.push_back(i);
    }
    return rows;
  };
  EXPECT_EQ(kept(), (std::vector<int>{0, 1, 3}));  // 1 and 2, then the first of the 5s
  problem = round_with({5, 5, 5, 5, 9});
  EXPECT_EQ(kept(), (std::vector<int>{0, 1, 2}));
  problem.rows_of_action = {{1, 3, 4}};
  EXPECT_EQ(kept(), (std::vector<int>{1, 3, 4}));
}

// A deadline that cannot be met is still served, as early as possible: the value rises by
// (1 + lateness_weight) per minute saved once late.
TEST(TimedValuesTest, ALateTaskIsServedAsEarlyAsPossible) {
  RoundProblem problem = round_with({30, 20});
  problem.actions[0].task.deadline = 5;  // both finish past it
  const TimedValueOptions options;
  const TimedValues timed = timed_values(problem, options);
  EXPECT_GT(timed.values()(0, 0), 0);
  EXPECT_NEAR(timed.values()(1, 0) - timed.values()(0, 0), 10 * (1 + options.lateness_weight),
              1e-9);
  EXPECT_EQ(make_auction_policy()->allocate(problem).robot_of_action, std::vector<int>{1});
}

// An emergency's minutes weigh more, and an older task's more than a new one's (aging): of two
// actions competing for one robot, the old one wins in the end.
TEST(TimedValuesTest, EmergenciesAndOldTasksWeighMore) {
  TaskTiming normal, emergency, old;
  emergency.emergency = true;
  old.release = -120;
  const TimedValueOptions options;
  EXPECT_DOUBLE_EQ(task_weight(normal, 0, options), 1);
  EXPECT_DOUBLE_EQ(task_weight(emergency, 0, options), options.emergency_weight);
  EXPECT_DOUBLE_EQ(task_weight(old, 0, options), 1 + 120 / options.aging_minutes);
}

// A busy robot that will be much closer wins the action for later: it stays on offer.
TEST(TimedValuesTest, AProspectiveRobotKeepsTheActionOnOffer) {
  RoundProblem problem = round_with({40, 6});
  problem.robots[1].prospective = true;
  problem.robots[1].free_at = 4;  // free at 4, then 2 minutes away
  const RoundAssignment answer = make_auction_policy()->allocate(problem);
  EXPECT_EQ(answer.robot_of_action, std::vector<int>{-1});
  problem.may_defer = false;  // nothing would follow this round: the free robot goes
  EXPECT_EQ(make_auction_policy()->allocate(problem).robot_of_action, std::vector<int>{0});
}

// An action whose predecessors end at 20: sending the robot now (it would wait 17 minutes)
// loses to deciding again when it must leave - a round is asked for then.
TEST(TimedValuesTest, AnUnreadyActionIsDecidedJustInTime) {
  RoundProblem problem = round_with({3});
  problem.actions[0].ready = 20;
  const TimedValues timed = timed_values(problem);
  ASSERT_EQ(timed.deferred_action, std::vector<int>{0});
  EXPECT_DOUBLE_EQ(timed.wake[0], 17);
  const RoundAssignment answer = make_auction_policy()->allocate(problem);
  EXPECT_EQ(answer.robot_of_action, std::vector<int>{-1});
  EXPECT_DOUBLE_EQ(answer.wake_at, 17);
  problem.actions[0].ready = 3.01;  // leaving now wastes less than wake_minutes: it goes now
  EXPECT_TRUE(timed_values(problem).deferred_action.empty());
  EXPECT_EQ(make_auction_policy()->allocate(problem).robot_of_action, std::vector<int>{0});
}

// Putting off is valued with one robot's own travel and span, never with the nearest robot's
// travel and the fastest robot's span: a slow robot 1 minute away (it could still leave later,
// span 9) and a fast one that must leave now (5 minutes away, span 3), the action ready at 5.
// Deferring would finish at 5 + 9 = 14, going now with the fast robot at 5 + 3 = 8: it goes.
TEST(TimedValuesTest, PuttingOffIsValuedWithOneRobotsOwnTimes) {
  RoundProblem problem = round_with({1, 5});
  problem.actions[0].ready = 5;
  problem.span(0, 0) = 9;
  problem.span(1, 0) = 3;
  const TimedValues timed = timed_values(problem);
  ASSERT_EQ(timed.deferred_action, std::vector<int>{0});
  EXPECT_DOUBLE_EQ(timed.wake[0], 4);  // the slow robot's moment to leave
  EXPECT_NEAR(timed.values()(1, 0) - timed.values()(2, 0), 14 - 8, 1e-9);
  EXPECT_EQ(make_auction_policy()->allocate(problem).robot_of_action, std::vector<int>{1});
}

// The bidder rules: an InNormal robot bids only on ready emergency actions, InEmergency on none.
TEST(TimedValuesTest, BusyRobotsBidOnlyOnReadyEmergencies) {
  RoundProblem problem = round_with({1, 1});
  problem.robots[0].availability = Availability::kInNormal;
  problem.robots[1].availability = Availability::kInEmergency;
  EXPECT_TRUE(std::isinf(timed_values(problem).values()(0, 0)));
  problem.actions[0].emergency = true;
  problem.actions[0].task.emergency = true;
  EXPECT_GT(timed_values(problem).values()(0, 0), 0);
  EXPECT_TRUE(std::isinf(timed_values(problem).values()(1, 0)));
  problem.actions[0].ready = 5;
  EXPECT_TRUE(std::isinf(timed_values(problem).values()(0, 0)));
}

// The scaled auction on small matrices of any sign, with forbidden pairs, against the Hungarian
// method: within (rows + columns) * epsilon.
TEST(ScaledAuctionTest, WithinItsBoundOnRandomMatrices) {
  std::mt19937 rng(5);
  for (int k = 0; k < 300; ++k) {
    const int rows = 1 + static_cast<int>(rng() % 8), cols = 1 + static_cast<int>(rng() % 8);
    Eigen::MatrixXd v(rows, cols);
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) {
        v(i, j) = rng() % 5 == 0 ? -std::numeric_limits<double>::infinity()
                                 : static_cast<double>(rng() % 40) - 10;
      }
    }
    double optimum = 0;
    optimal_round(v, &optimum);
    const AuctionRoundResult result = scaled_auction_round(v, 0.01);
    EXPECT_LE(optimum - assignment_value(v, result.robot_of_action), (rows + cols) * 0.01 + 1e-9)
        << k;
    for (int j = 0; j < cols; ++j) {
      const int i = result.robot_of_action[j];
      if (i >= 0) {
        EXPECT_GT(v(i, j), 0);  // never a pair worth nothing
      }
    }
  }
  EXPECT_THROW(scaled_auction_round(Eigen::MatrixXd::Ones(1, 1), 0), std::invalid_argument);
}

TEST(TimedValuesTest, OptionsByName) {
  TimedValueOptions options;
  set_timed_value_option(options, "deadlines", "off");
  set_timed_value_option(options, "emergency_weight", "3");
  EXPECT_FALSE(options.deadlines);
  EXPECT_DOUBLE_EQ(options.emergency_weight, 3);
  EXPECT_THROW(set_timed_value_option(options, "luck", "1"), std::invalid_argument);
  EXPECT_THROW(set_timed_value_option(options, "aging", "maybe"), std::invalid_argument);
  EXPECT_THROW(set_timed_value_option(options, "wait_weight", "-1"), std::invalid_argument);
  EXPECT_EQ(timed_value_ablation().size(), 7u);
}

// The auction on the values of random rounds (prospective and waiting robots, unready actions,
// deadlines, emergencies) is within (rows + actions) * epsilon of the Hungarian optimum of the
// same values - the policy's own answer included.
TEST(TimedValuesTest, AuctionWithinItsBoundOfTheHungarianOptimum) {
  for (const auto& [n, m] :
       std::vector<std::pair<int, int>>{{5, 5}, {12, 30}, {40, 15}, {60, 60}}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const RoundProblem problem = bench::random_timed_round(n, m, seed);
      const TimedValues timed = timed_values(problem);
      for (int i = 0; i < timed.rows; ++i) {
        for (int j = 0; j < m; ++j) {
          const double v = timed.values()(i, j);
          EXPECT_TRUE(v > 0 || v == -std::numeric_limits<double>::infinity());
        }
      }
      // The policy's epsilon: the round's, at most epsilon_minutes.
      const double epsilon = std::min(problem.epsilon, TimedValueOptions{}.epsilon_minutes);
      double optimum = 0;
      optimal_round(Eigen::MatrixXd(timed.values()), &optimum);
      // Both solvers the policy uses: the plain auction (within rows * epsilon) and the one with
      // epsilon-scaling (within (rows + actions) * epsilon).
      const AuctionRoundResult plain = auction_round(timed.values(), epsilon);
      const AuctionRoundResult scaled = scaled_auction_round(timed.values(), epsilon);
      EXPECT_LE(optimum - assignment_value(timed.values(), plain.robot_of_action),
                timed.rows * epsilon + 1e-6)
          << n << "x" << m << " seed " << seed;
      EXPECT_LE(optimum - assignment_value(timed.values(), scaled.robot_of_action),
                (timed.rows + m) * epsilon + 1e-6)
          << n << "x" << m << " seed " << seed;
      // The policy assigns the real robots' part of the one it used: the plain auction unless
      // that took more than kPlainAuctionBidsPerEntry bids per row and action.
      const AuctionRoundResult capped = auction_round(
          timed.values(), epsilon, kPlainAuctionBidsPerEntry * (timed.rows + timed.cols));
      const AuctionRoundResult& used = capped.complete ? capped : scaled;
      const RoundAssignment answer = make_auction_policy()->allocate(problem);
      for (int j = 0; j < m; ++j) {
        const int i = used.robot_of_action[j];
        const bool real = i >= 0 && i < n && !problem.robots[i].prospective;
        EXPECT_EQ(answer.robot_of_action[j], real ? i : -1);
      }
    }
  }
}

}  // namespace
}  // namespace fleetplan::dispatcher
