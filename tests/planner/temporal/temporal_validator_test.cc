#include "planner/temporal/temporal_validator.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace fleetplan::planner::temporal {
namespace {

using Kind = TemporalViolation::Kind;

class TurtlebotPlans : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    task_ = new GroundTemporalTask(ground_temporal(
        load_temporal_task(
            testing::repo_file("domains/rosplan-turtlebot/domain.pddl"),
            testing::repo_file("problems/rosplan-turtlebot/initial_state_problem.pddl")),
        {.remove_irrelevant = false}));
  }
  static void TearDownTestSuite() { delete task_; }

  TemporalValidationReport check(const std::string& text) {
    return validate_temporal_plan(*task_, read_temporal_plan(text, "plan"));
  }

  // OPTIC-style: happenings that depend on each other 0.001 apart; makespan 11.007.
  static constexpr const char* kValid =
      "0.000: (undock kenny wp0)  [2.000]\n"
      "2.001: (localise kenny)  [1.000]\n"
      "3.002: (goto_waypoint kenny wp0 wp1)  [1.000]\n"
      "4.003: (goto_waypoint kenny wp1 wp2)  [1.000]\n"
      "5.004: (goto_waypoint kenny wp2 wp3)  [1.000]\n"
      "6.005: (goto_waypoint kenny wp3 wp4)  [1.000]\n"
      "7.006: (goto_waypoint kenny wp4 wp0)  [1.000]\n"
      "8.007: (dock kenny wp0)  [3.000]\n";

  static GroundTemporalTask* task_;
};
GroundTemporalTask* TurtlebotPlans::task_ = nullptr;

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST_F(TurtlebotPlans, ValidPlan) {
  const TemporalValidationReport r = check(kValid);
  EXPECT_TRUE(r.valid) << r.format();
  EXPECT_NEAR(r.makespan, 11.007, 1e-9);
  EXPECT_EQ(r.happenings, 16);
}

TEST_F(TurtlebotPlans, StartConditionBeforeItHolds) {
  const auto r = check(replace(kValid, "3.002: (goto_waypoint kenny wp0 wp1)",
                               "2.500: (goto_waypoint kenny wp0 wp1)"));
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kStartCondition);
  EXPECT_EQ(r.failure->step, 2);
  EXPECT_EQ(r.failure->details, std::vector<std::string>{"(localised kenny)"});
}

TEST_F(TurtlebotPlans, DurationMustMatch) {
  const auto r = check(replace(kValid, "(localise kenny)  [1.000]", "(localise kenny)  [0.900]"));
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kBadDuration);
  EXPECT_EQ(r.failure->step, 1);
}

TEST_F(TurtlebotPlans, DurationMissing) {
  const auto r = check(replace(kValid, "(localise kenny)  [1.000]", "(localise kenny)"));
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kMissingDuration);
}

TEST_F(TurtlebotPlans, OverAllViolatedInsideTheInterval) {
  // localise needs (undocked kenny) over all; dock deletes it at its start, at 8.007.
  const auto r = check(std::string(kValid) + "7.500: (localise kenny)  [1.000]\n");
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kInvariant);
  EXPECT_EQ(r.failure->step, 8);
  EXPECT_NEAR(r.failure->time, 8.007, 1e-9);
  EXPECT_EQ(r.failure->details, std::vector<std::string>{"(undocked kenny)"});
}

TEST_F(TurtlebotPlans, MutexHappeningsNeedEpsilonSeparation) {
  // localise ends at 8.007 needing (undocked kenny); dock deletes it at 8.007.
  const auto clash = check(std::string(kValid) + "7.007: (localise kenny)  [1.000]\n");
  ASSERT_TRUE(clash.failure);
  EXPECT_EQ(clash.failure->kind, Kind::kMutexHappening) << clash.format();
  // One epsilon earlier it is fine...
  EXPECT_TRUE(check(std::string(kValid) + "7.006: (localise kenny)  [1.000]\n").valid);
  // ...unless the tolerance is coarser, as VAL's default 0.01.
  const auto coarse = validate_temporal_plan(
      *task_, read_temporal_plan(std::string(kValid) + "7.006: (localise kenny)  [1.000]\n", "p"),
      {.tolerance = 0.01});
  EXPECT_FALSE(coarse.valid);
}

TEST_F(TurtlebotPlans, SelfOverlap) {
  const auto r = check(std::string(kValid) + "2.500: (localise kenny)  [1.000]\n");
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kSelfOverlap);
}

TEST_F(TurtlebotPlans, UnknownActionAndUnmetGoal) {
  auto r = check(std::string(kValid) + "9.000: (fly kenny)  [1.000]\n");
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kUnknownAction);
  EXPECT_EQ(r.failure->step, 8);
  r = check(replace(kValid, "8.007: (dock kenny wp0)  [3.000]\n", ""));
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kUnmetGoal);
  EXPECT_EQ(r.failure->details, std::vector<std::string>{"(docked kenny)"});
}

TEST(TemporalValidator, TimedLiteralsAndAtEndConditions) {
  const GroundTemporalTask task =
      ground_temporal(testing::lifted_from_text(testing::kTinyDomain, testing::kTinyProblem),
                      {.remove_irrelevant = false});
  auto check = [&](const std::string& text) {
    return validate_temporal_plan(task, read_temporal_plan(text, "plan"));
  };
  EXPECT_TRUE(check("6.000: (work) [5.000]\n0.000: (rest) [2.500]\n").valid);
  const auto early = check("0.000: (work) [5.000]\n0.000: (rest) [2.000]\n");
  ASSERT_TRUE(early.failure);
  EXPECT_EQ(early.failure->kind, Kind::kEndCondition);
  EXPECT_EQ(early.failure->details, std::vector<std::string>{"(open)"});
  const auto late = check("16.000: (work) [5.000]\n0.000: (rest) [2.000]\n");
  ASSERT_TRUE(late.failure);
  EXPECT_EQ(late.failure->kind, Kind::kEndCondition);
  const auto longer = check("6.000: (work) [5.000]\n0.000: (rest) [4.000]\n");
  ASSERT_TRUE(longer.failure);
  EXPECT_EQ(longer.failure->kind, Kind::kBadDuration);
}

TEST(TemporalPlanReader, ReadsAndFormats) {
  const TemporalPlan plan = read_temporal_plan(
      "; a comment\n0.000: (Goto_Waypoint kenny wp0 wp1)  [60.000]\n"
      "60.001: (load-truck a b c)\n",
      "p");
  ASSERT_EQ(plan.steps.size(), 2u);
  EXPECT_EQ(plan.steps[0].to_string(), "(goto_waypoint kenny wp0 wp1)");
  EXPECT_FALSE(plan.steps[1].duration);
  EXPECT_NEAR(plan.makespan(), 60.001, 1e-9);
  EXPECT_EQ(format_temporal_plan(plan),
            "0.000: (goto_waypoint kenny wp0 wp1)  [60.000]\n60.001: (load-truck a b c)\n");
  EXPECT_THROW(read_temporal_plan("0.000 (a)\n", "p"), SyntaxError);
  EXPECT_THROW(read_temporal_plan("0.000: (a [1]\n", "p"), SyntaxError);
}

}  // namespace
}  // namespace fleetplan::planner::temporal
