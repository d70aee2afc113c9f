#include "planner/temporal/temporal_task.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "planner/temporal/temporal_search.h"
#include "planner/temporal/temporal_validator.h"
#include "test_util.h"

namespace fleetplan::planner::temporal {
namespace {

using testing::repo_file;

TEST(TemporalTask, CompilesDurativeActionsIntoSnapPairs) {
  const LiftedTemporalTask lifted =
      load_temporal_task(repo_file("domains/rosplan-turtlebot/domain.pddl"),
                         repo_file("problems/rosplan-turtlebot/initial_state_problem.pddl"));
  ASSERT_EQ(lifted.durative.size(), 4u);
  const DurativeSchema& go = lifted.durative[0];
  EXPECT_EQ(go.name, "goto_waypoint");
  EXPECT_EQ(lifted.task.actions[go.start_action].name, "goto_waypoint-start");
  EXPECT_EQ(lifted.task.actions[go.end_action].name, "goto_waypoint-end");
  EXPECT_GE(lifted.task.find_predicate("running-goto_waypoint"), 0);

  const GroundTemporalTask ground = ground_temporal(lifted);
  const int d = ground.find_durative("(goto_waypoint kenny wp0 wp1)");
  ASSERT_GE(d, 0);
  EXPECT_DOUBLE_EQ(ground.actions[d].min_duration, 1.0);
  EXPECT_DOUBLE_EQ(ground.actions[d].max_duration, 1.0);
  // over all (undocked kenny) is fluent: the invariant keeps it.
  ASSERT_EQ(ground.actions[d].invariant.pos.size(), 1u);
  EXPECT_EQ(ground.task.facts[ground.actions[d].invariant.pos[0]].name, "(undocked kenny)");
  EXPECT_EQ(ground.kind[ground.actions[d].start], GroundTemporalTask::Kind::kStart);
  EXPECT_EQ(ground.kind[ground.actions[d].end], GroundTemporalTask::Kind::kEnd);
}

TEST(TemporalTask, DurationsFromStaticFunctionsAndTimedLiterals) {
  const LiftedTemporalTask lifted =
      load_temporal_task(repo_file("domains/rosplan-iros/domain.pddl"),
                         repo_file("problems/rosplan-iros/problem_w6_m4_g3_deadlines.pddl"));
  EXPECT_EQ(lifted.timed_literals.size(), 3u);
  const GroundTemporalTask ground = ground_temporal(lifted, {.remove_irrelevant = false});
  const int d = ground.find_durative("(goto_waypoint robot0 wp0 wp1)");
  ASSERT_GE(d, 0);
  EXPECT_DOUBLE_EQ(ground.actions[d].min_duration, 27.0);
  // No (distance wp0 wp0) in :init: the duration is undefined, the instance unusable.
  EXPECT_LT(ground.find_durative("(goto_waypoint robot0 wp0 wp0)"), 0);
  ASSERT_EQ(ground.timed_literals.size(), 3u);
  EXPECT_DOUBLE_EQ(ground.timed_literals[0].time, 258.0);
  EXPECT_FALSE(ground.timed_literals[0].is_add);
}

TEST(TemporalTask, DurationInequalitiesAndMetric) {
  const GroundTemporalTask ground =
      ground_temporal(testing::lifted_from_text(testing::kTinyDomain, testing::kTinyProblem));
  EXPECT_TRUE(ground.minimize_total_time);
  const int rest = ground.find_durative("(rest)");
  ASSERT_GE(rest, 0);
  EXPECT_DOUBLE_EQ(ground.actions[rest].min_duration, 1.0);
  EXPECT_DOUBLE_EQ(ground.actions[rest].max_duration, 3.0);
  // (open) only changes by timed literals; it must stay a fluent fact.
  EXPECT_EQ(ground.timed_literals.size(), 2u);
}

TEST(TemporalTask, UntimedConditionIsAnError) {
  const char* domain = R"(
(define (domain bad) (:requirements :durative-actions)
  (:predicates (p))
  (:durative-action a :parameters () :duration (= ?duration 1)
    :condition (p) :effect (at end (p))))
)";
  const char* problem = "(define (problem b) (:domain bad) (:init) (:goal (p)))";
  EXPECT_THROW(testing::lifted_from_text(domain, problem), SemanticError);
}

// temporal-machine-shop declares `kiln0 - kiln8` and `kiln0 - kiln20`: as VAL and OPTIC, one
// object of both types, with a warning at the second declaration; the task is then planned.
// Baking needs the kiln ready over all, so it must run inside a firing (required concurrency).
constexpr const char* kShopDomain = R"(
(define (domain shop) (:requirements :strips :typing :durative-actions)
  (:types piece kiln8 kiln20 - kiln)
  (:predicates (energy) (ready ?k - kiln) (baked ?p - piece) (glazed ?p - piece))
  (:durative-action fire-kiln1 :parameters (?k - kiln8) :duration (= ?duration 8)
    :condition (over all (energy))
    :effect (and (at start (ready ?k)) (at end (not (ready ?k)))))
  (:durative-action fire-kiln2 :parameters (?k - kiln20) :duration (= ?duration 20)
    :condition (over all (energy))
    :effect (and (at start (ready ?k)) (at end (not (ready ?k)))))
  (:durative-action bake :parameters (?p - piece ?k - kiln8) :duration (= ?duration 5)
    :condition (over all (ready ?k)) :effect (at end (baked ?p)))
  (:durative-action glaze :parameters (?p - piece ?k - kiln20) :duration (= ?duration 15)
    :condition (and (at start (baked ?p)) (over all (ready ?k))) :effect (at end (glazed ?p))))
)";

std::string shop_problem(const std::string& second_type) {
  return "(define (problem shop-1) (:domain shop)\n"
         "  (:objects kiln0 - kiln8\n"
         "            kiln0 - " +
         second_type +
         "\n"
         "            vase - piece)\n"
         "  (:init (energy))\n"
         "  (:goal (glazed vase)))\n";
}

TEST(TemporalTask, ObjectDeclaredWithTwoTypesIsOfBoth) {
  std::vector<Diagnostic> warnings;
  const LiftedTemporalTask lifted =
      build_temporal_task(pddl::parse_domain(kShopDomain, "domain.pddl"),
                          pddl::parse_problem(shop_problem("kiln20"), "problem.pddl"), &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].where.line, 3);
  EXPECT_NE(warnings[0].message.find("'kiln0'"), std::string::npos) << warnings[0].message;
  EXPECT_NE(warnings[0].message.find("kiln8 and kiln20"), std::string::npos);
  const LiftedTask& task = lifted.task;
  const int kiln0 = task.find_object("kiln0");
  ASSERT_GE(kiln0, 0);
  EXPECT_EQ(std::count_if(task.objects.begin(), task.objects.end(),
                          [](const Object& o) { return o.name == "kiln0"; }),
            1);
  for (const char* type : {"kiln8", "kiln20", "kiln"}) {
    const auto& members = task.objects_of_type[task.find_type(type)];
    EXPECT_EQ(std::count(members.begin(), members.end(), kiln0), 1) << type;
  }
  // Planned, and valid: bake inside fire-kiln1, glaze inside fire-kiln2, both on kiln0.
  const TemporalPlan plan = solve_temporal(ground_temporal(lifted));
  const auto report = validate_temporal_plan(lifted, plan);
  EXPECT_TRUE(report.valid) << report.format() << "\n" << format_temporal_plan(plan);
  EXPECT_EQ(plan.steps.size(), 4u) << format_temporal_plan(plan);
}

TEST(TemporalTask, ObjectDeclaredTwiceWithOneTypeIsStillAnError) {
  EXPECT_THROW(build_temporal_task(pddl::parse_domain(kShopDomain, "domain.pddl"),
                                   pddl::parse_problem(shop_problem("kiln8"), "problem.pddl")),
               SemanticError);
}

}  // namespace
}  // namespace fleetplan::planner::temporal
