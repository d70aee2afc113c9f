#include "planner/temporal/temporal_validator.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace fleetplan::planner::temporal {
namespace {

using Kind = TemporalViolation::Kind;

class TurtlebotPlans : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    task_ = new LiftedTemporalTask(load_temporal_task(
        testing::repo_file("domains/rosplan-turtlebot/domain.pddl"),
        testing::repo_file("problems/rosplan-turtlebot/initial_state_problem.pddl")));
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

  static LiftedTemporalTask* task_;
};
LiftedTemporalTask* TurtlebotPlans::task_ = nullptr;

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
  const LiftedTemporalTask task =
      testing::lifted_from_text(testing::kTinyDomain, testing::kTinyProblem);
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

// Mutations of a valid plan that the validator must reject, on a domain whose durations come
// from a static function and where one action must run inside another (look while the lamp is
// lit).
class LabPlans : public ::testing::Test {
 protected:
  static constexpr const char* kDomain = R"(
(define (domain lab) (:requirements :typing :durative-actions)
  (:types place)
  (:functions (distance ?a ?b - place))
  (:predicates (at ?p - place) (dark) (lit) (seen ?p - place))
  (:durative-action go :parameters (?a ?b - place)
    :duration (= ?duration (distance ?a ?b))
    :condition (at start (at ?a))
    :effect (and (at start (not (at ?a))) (at end (at ?b))))
  (:durative-action lamp :parameters ()
    :duration (= ?duration 4)
    :condition (at start (dark))
    :effect (and (at start (not (dark))) (at start (lit)) (at end (not (lit))) (at end (dark))))
  (:durative-action look :parameters (?p - place)
    :duration (= ?duration 1)
    :condition (and (at start (lit)) (over all (at ?p)) (over all (lit)))
    :effect (at end (seen ?p))))
)";
  static constexpr const char* kProblem = R"(
(define (problem lab-1) (:domain lab)
  (:objects p1 p2 p3 - place)
  (:init (at p1) (dark) (= (distance p1 p2) 10) (= (distance p2 p1) 10))
  (:goal (seen p2)))
)";
  static constexpr const char* kValid =
      "0.000: (go p1 p2)  [10.000]\n10.001: (lamp)  [4.000]\n10.002: (look p2)  [1.000]\n";

  LabPlans() : task_(testing::lifted_from_text(kDomain, kProblem)) {}
  TemporalValidationReport check(const std::string& text) const {
    return validate_temporal_plan(task_, read_temporal_plan(text, "plan"));
  }
  LiftedTemporalTask task_;
};

TEST_F(LabPlans, ValidPlanAndItsLatestVariant) {
  EXPECT_TRUE(check(kValid).valid) << check(kValid).format();
  // look may end as late as one epsilon before the lamp goes out.
  EXPECT_TRUE(check(replace(kValid, "10.002: (look p2)", "13.000: (look p2)")).valid);
}

TEST_F(LabPlans, ShortenedDistanceDurationIsRejected) {
  const auto r = check(replace(kValid, "(go p1 p2)  [10.000]", "(go p1 p2)  [9.000]"));
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kBadDuration);
  EXPECT_EQ(r.failure->step, 0);
  EXPECT_EQ(r.failure->details.at(1), "required in [10.000, 10.000]");
}

TEST_F(LabPlans, DurationOfAnUndefinedDistanceIsRejected) {
  const auto r = check(std::string(kValid) + "20.000: (go p2 p3)  [1.000]\n");
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kBadDuration);
  EXPECT_EQ(r.failure->step, 3);
  EXPECT_NE(r.failure->details.at(1).find("(distance p2 p3)"), std::string::npos);
}

TEST_F(LabPlans, MutexPairWithoutEpsilonIsRejected) {
  // look ends at 14.001, when the lamp's end deletes (lit), which look needs over all.
  const auto r = check(replace(kValid, "10.002: (look p2)", "13.001: (look p2)"));
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kMutexHappening) << r.format();
  EXPECT_EQ(r.failure->details.back(), "on (lit)");
}

TEST_F(LabPlans, BrokenOverAllIsRejected) {
  // Leaving p2 while looking at it.
  auto r = check(std::string(kValid) + "10.500: (go p2 p1)  [10.000]\n");
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kInvariant) << r.format();
  EXPECT_EQ(r.failure->step, 2);
  EXPECT_EQ(r.failure->details, std::vector<std::string>{"(at p2)"});
  // The lamp goes out while looking.
  r = check(replace(kValid, "10.002: (look p2)", "13.500: (look p2)"));
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kInvariant) << r.format();
  EXPECT_NEAR(r.failure->time, 14.001, 1e-9);
}

TEST_F(LabPlans, WrongArgumentsAreReported) {
  auto r = check(std::string(kValid) + "20.000: (go p2)  [1.000]\n");
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kUnknownAction);
  r = check(std::string(kValid) + "20.000: (go p2 nowhere)  [1.000]\n");
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kUnknownAction);
  EXPECT_EQ(r.failure->details, std::vector<std::string>{"unknown object nowhere"});
  // A snap action of the compilation is not an action of the domain.
  r = check(std::string(kValid) + "20.000: (go-start p2 p1)\n");
  ASSERT_TRUE(r.failure);
  EXPECT_EQ(r.failure->kind, Kind::kUnknownAction);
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
