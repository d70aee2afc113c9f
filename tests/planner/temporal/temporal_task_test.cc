#include "planner/temporal/temporal_task.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace fleetplan::planner::temporal
