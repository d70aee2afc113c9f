#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dispatcher/policies/policy.h"

namespace fleetplan::dispatcher {
namespace {

OfferedAction offered(int id, bool emergency, double price_base, double priority) {
  OfferedAction action;
  action.id = id;
  action.emergency = emergency;
  action.price_base = price_base;
  action.priority = priority;
  return action;
}

Candidate candidate(int robot, Availability availability, bool holds_any) {
  Candidate c;
  c.robot = robot;
  c.availability = availability;
  c.holds_any = holds_any;
  return c;
}

// Three robots (Available, InNormal, InEmergency) and two actions (normal, emergency), all
// capable except robot 0 on action 1; c = 0.5, price_base 10, d = 1 everywhere.
RoundProblem three_by_two() {
  RoundProblem problem;
  problem.epsilon = 0.25;
  problem.actions = {offered(0, false, 10, 1), offered(1, true, 10, 2)};
  problem.robots = {candidate(0, Availability::kAvailable, false),
                    candidate(1, Availability::kInNormal, true),
                    candidate(2, Availability::kInEmergency, true)};
  problem.suitability = Eigen::MatrixXd::Constant(3, 2, 0.5);
  problem.suitability(0, 1) = 0;
  problem.distance = Eigen::MatrixXd::Constant(3, 2, 1.0);
  return problem;
}

TEST(BidValuesTest, Equation9UnderBidderRules) {
  const Eigen::MatrixXd v = bid_values(three_by_two());
  EXPECT_DOUBLE_EQ(v(0, 0), 0.5 * 10 * 1 - 1);  // Available bids on a normal action
  EXPECT_TRUE(std::isinf(v(0, 1)));             // lacks the capability: c = 0, no bid
  EXPECT_TRUE(std::isinf(v(1, 0)));             // InNormal: no normal actions
  EXPECT_DOUBLE_EQ(v(1, 1), 0.5 * 10 * 2 - 1);  // ... but emergency ones
  EXPECT_TRUE(std::isinf(v(2, 0)));             // InEmergency: nothing
  EXPECT_TRUE(std::isinf(v(2, 1)));
}

TEST(PolicyTest, PaperAuctionGivesTheEmergencyToTheInNormalRobot) {
  auto auction = make_policy("auction-paper");
  const RoundAssignment answer = auction->allocate(three_by_two());
  EXPECT_EQ(answer.robot_of_action, (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(answer.total_value, 4 + 9);
  EXPECT_EQ(answer.bidders, 2);
}

TEST(PolicyTest, OptimalRoundAgreesOnTheSmallCase) {
  const RoundAssignment answer = make_policy("optimal-round")->allocate(three_by_two());
  EXPECT_EQ(answer.robot_of_action, (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(answer.total_value, 13);
}

// Greedy: release order, nearest capable robot holding nothing. Robot 1 is nearest to both
// actions but holds something (locked); robot 0 is free but lacks action 1's capability.
TEST(PolicyTest, GreedyTakesTheNearestFreeCapableRobot) {
  RoundProblem problem = three_by_two();
  problem.robots[1].holds_any = false;  // now free
  problem.robots[2].holds_any = false;  // free too, farther
  problem.distance << 3, 3,             //
      1, 1,                             //
      2, 2;
  const RoundAssignment answer = make_policy("greedy")->allocate(problem);
  // action 0 -> robot 1 (nearest); action 1 -> robot 2 (robot 1 taken, robot 0 incapable).
  EXPECT_EQ(answer.robot_of_action, (std::vector<int>{1, 2}));
  problem.robots[1].holds_any = true;
  problem.robots[2].holds_any = true;
  EXPECT_EQ(make_policy("greedy")->allocate(problem).robot_of_action, (std::vector<int>{0, -1}));
}

TEST(PolicyTest, NamesAndUnknownPolicy) {
  EXPECT_EQ(policy_names(),
            (std::vector<std::string>{"auction", "auction-paper", "greedy", "optimal-round"}));
  for (const std::string& name : policy_names()) EXPECT_EQ(make_policy(name)->name(), name);
  EXPECT_THROW(make_policy("lottery"), std::invalid_argument);
}

}  // namespace
}  // namespace fleetplan::dispatcher
