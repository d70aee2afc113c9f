#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "dispatcher/policies/auction_round.h"
#include "dispatcher/policies/hungarian.h"

namespace fleetplan::dispatcher {
namespace {

constexpr double kNo = -std::numeric_limits<double>::infinity();

double total_of(const Eigen::MatrixXd& v, const std::vector<int>& robot_of_action) {
  double total = 0;
  for (int j = 0; j < static_cast<int>(robot_of_action.size()); ++j) {
    if (robot_of_action[j] >= 0) total += v(robot_of_action[j], j);
  }
  return total;
}

// Two robots want the same action; worked out by hand with epsilon = 0.1.
// v = [[10, 4], [9, 8]]. Round 1: r0 best a0 (net 10), second 4 -> bids 0 + 6 + 0.1 = 6.1;
// r1 best a0 (net 9), second 8 -> bids 0 + 1 + 0.1 = 1.1. a0 -> r0 at 6.1. Round 2: r1 nets
// a0: 2.9, a1: 8 -> bids on a1: 0 + 8 - 2.9 + 0.1 = 5.2. Done: r0-a0, r1-a1 (the optimum 18).
TEST(AuctionRoundTest, HandWorkedContest) {
  Eigen::MatrixXd v(2, 2);
  v << 10, 4,  //
      9, 8;
  const AuctionRoundResult result = auction_round(v, 0.1);
  EXPECT_EQ(result.robot_of_action, (std::vector<int>{0, 1}));
  EXPECT_NEAR(result.prices[0], 6.1, 1e-12);
  EXPECT_NEAR(result.prices[1], 5.2, 1e-12);
  EXPECT_EQ(result.bids, 3);
}

// A robot never bids without a positive net value, nor where it may not bid (-inf).
TEST(AuctionRoundTest, NoBidWithoutPositiveValue) {
  Eigen::MatrixXd v(3, 2);
  v << -1, kNo,  //
      kNo, kNo,  //
      kNo, 3;
  const AuctionRoundResult result = auction_round(v, 0.01);
  EXPECT_EQ(result.robot_of_action, (std::vector<int>{-1, 2}));
  EXPECT_EQ(result.action_of_robot, (std::vector<int>{-1, -1, 1}));
}

// Three robots, one action: the second-best is "stay out" (0), prices rise until only the
// robot with the highest value still gains; it wins.
TEST(AuctionRoundTest, MoreRobotsThanActionsTerminates) {
  Eigen::MatrixXd v(3, 1);
  v << 5, 7, 6;
  const AuctionRoundResult result = auction_round(v, 0.5);
  EXPECT_EQ(result.robot_of_action, std::vector<int>{1});
}

// The n * epsilon guarantee (n = robots) against the Hungarian optimum, on random square and
// rectangular instances with forbidden pairs and values of both signs.
TEST(AuctionRoundTest, WithinNEpsilonOfHungarian) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> value(-10, 30);
  std::uniform_real_distribution<double> unit(0, 1);
  const int shapes[][2] = {{1, 1},  {5, 5},   {20, 20}, {3, 12},
                           {12, 3}, {40, 25}, {25, 40}, {60, 60}};
  int checked = 0;
  for (const auto& shape : shapes) {
    for (int trial = 0; trial < 25; ++trial) {
      const int n = shape[0];
      const int m = shape[1];
      Eigen::MatrixXd v(n, m);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) v(i, j) = unit(rng) < 0.2 ? kNo : value(rng);
      const double epsilon = trial % 2 == 0 ? 1.0 / (n + 1) : 0.5;
      const AuctionRoundResult auction = auction_round(v, epsilon);
      double optimum = 0;
      optimal_round(v, &optimum);
      const double achieved = total_of(v, auction.robot_of_action);
      EXPECT_LE(achieved, optimum + 1e-9) << n << "x" << m;
      EXPECT_GE(achieved, optimum - n * epsilon - 1e-9) << n << "x" << m << " trial " << trial;
      // A consistent assignment: each robot at most one action, each pair allowed and positive.
      for (int j = 0; j < m; ++j) {
        const int i = auction.robot_of_action[j];
        if (i < 0) continue;
        EXPECT_EQ(auction.action_of_robot[i], j);
        EXPECT_GT(v(i, j), 0);
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 200);
}

TEST(AuctionRoundTest, RejectsNonPositiveEpsilon) {
  EXPECT_THROW(auction_round(Eigen::MatrixXd::Zero(1, 1), 0), std::invalid_argument);
}

}  // namespace
}  // namespace fleetplan::dispatcher
