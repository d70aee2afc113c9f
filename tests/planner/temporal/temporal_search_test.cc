#include "planner/temporal/temporal_search.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "planner/temporal/stn.h"
#include "planner/temporal/temporal_validator.h"
#include "test_util.h"

namespace fleetplan::planner::temporal {
namespace {

TEST(SimpleTemporalNetwork, EarliestTimesAndInconsistency) {
  SimpleTemporalNetwork stn;
  const int a = stn.add_node(), b = stn.add_node();
  stn.add_min_gap(0, a, 0);
  stn.add_bounds(a, b, 5, 5);
  ASSERT_TRUE(stn.propagate());
  EXPECT_DOUBLE_EQ(stn.earliest(b), 5);
  // A deadline: b at most 4 after the origin.
  SimpleTemporalNetwork late = stn;
  late.add_min_gap(b, 0, -4);
  EXPECT_FALSE(late.propagate());
  // c between a and b, 1 after a, 1 before b: fine; 3 before b: a must move.
  const int c = stn.add_node();
  stn.add_min_gap(a, c, 1);
  stn.add_min_gap(c, b, 1);
  ASSERT_TRUE(stn.propagate());
  EXPECT_DOUBLE_EQ(stn.earliest(c), 1);
  stn.add_min_gap(c, 0, -0.5);  // c no later than 0.5: impossible
  EXPECT_FALSE(stn.propagate());
}

struct Golden {
  const char* label;
  const char* domain;
  const char* problem;
  // OPTIC's makespan (optic.tsv) where we match it, else the stated bound (OPTIC's x 1.2 / 1.3).
  double max_makespan;
};

class RosplanGolden : public ::testing::TestWithParam<Golden> {};

TEST_P(RosplanGolden, SolvesAndValidates) {
  const std::string dir = std::string(FLEETPLAN_SHARED_DIR) + "/benchmarks-temporal/rosplan/";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no shared benchmarks at " << dir;
  const Golden g = GetParam();
  const LiftedTemporalTask lifted = load_temporal_task(dir + g.domain, dir + g.problem);
  const TemporalPlan plan = solve_temporal(ground_temporal(lifted));
  // Validate on the lifted task, independently of the grounder, from the printed plan.
  const TemporalValidationReport report =
      validate_temporal_plan(lifted, read_temporal_plan(format_temporal_plan(plan), "plan"));
  EXPECT_TRUE(report.valid) << report.format() << "\n" << format_temporal_plan(plan);
  EXPECT_LE(plan.makespan(), g.max_makespan + 1e-6) << format_temporal_plan(plan);
  EXPECT_FALSE(plan.steps.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Files, RosplanGolden,
    ::testing::Values(
        Golden{"turtlebot", "turtlebot/domain.pddl", "turtlebot/initial_state_problem.pddl",
               11.007},
        Golden{"demos", "demos/domain_turtlebot.pddl", "demos/problem_turtlebot.pddl", 370.006},
        Golden{"iros_w5_m4_g2", "iros/domain_robot_delivery.pddl", "iros/problem_w5_m4_g2.pddl",
               67.001 * 1.2},
        Golden{"iros_w6_m4_g3_deadlines", "iros/domain_robot_delivery.pddl",
               "iros/problem_w6_m4_g3_deadlines.pddl", 140.002 * 1.3},
        Golden{"test_domain", "test_domain/domain.pddl", "test_domain/test_problem.pddl", 0.001},
        Golden{"amazon", "amazon/domain.pddl", "amazon/problem.pddl", 0.006}),
    [](const ::testing::TestParamInfo<Golden>& param) { return std::string(param.param.label); });

// IPC 2011 temporal satisficing, the fast ones: the plan validates on the lifted task and its
// makespan is within the stated bound: OPTIC's (optic.tsv) where we match it, else OPTIC's times
// the factor in the label's comment.
class IpcGolden : public ::testing::TestWithParam<Golden> {};

TEST_P(IpcGolden, SolvesAndValidates) {
  const std::string dir = std::string(FLEETPLAN_SHARED_DIR) + "/benchmarks-temporal/ipc2011/";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no shared benchmarks at " << dir;
  const Golden g = GetParam();
  const LiftedTemporalTask lifted = load_temporal_task(dir + g.domain, dir + g.problem);
  const TemporalPlan plan = solve_temporal(ground_temporal(lifted));
  const TemporalValidationReport report =
      validate_temporal_plan(lifted, read_temporal_plan(format_temporal_plan(plan), "plan"));
  EXPECT_TRUE(report.valid) << report.format() << "\n" << format_temporal_plan(plan);
  EXPECT_LE(plan.makespan(), g.max_makespan + 1e-6) << format_temporal_plan(plan);
}

INSTANTIATE_TEST_SUITE_P(
    Files, IpcGolden,
    ::testing::Values(
        Golden{"crew_planning_1", "crew-planning-temporal-satisficing/domain.pddl",
               "crew-planning-temporal-satisficing/instances/instance-1.pddl", 2880.001},
        // Required concurrency: mending only while a match burns. OPTIC x 1.1.
        Golden{"match_cellar_1", "match-cellar-temporal-satisficing/domain.pddl",
               "match-cellar-temporal-satisficing/instances/instance-1.pddl", 12.006 * 1.1},
        Golden{"peg_solitaire_3", "peg-solitaire-temporal-satisficing/domain.pddl",
               "peg-solitaire-temporal-satisficing/instances/instance-3.pddl", 6.005},
        // OPTIC x 1.4 (we find 30.013).
        Golden{"floor_tile_1", "floor-tile-temporal-satisficing/domain.pddl",
               "floor-tile-temporal-satisficing/instances/instance-1.pddl", 23.008 * 1.4},
        // One domain file per instance. OPTIC x 1.25 (we find 178.039).
        Golden{"openstacks_1", "openstacks-temporal-satisficing/domains/domain-1.pddl",
               "openstacks-temporal-satisficing/instances/instance-1.pddl", 150.041 * 1.25},
        // Required concurrency (open a door only while its knob is turned); unsolved in 60 s
        // until start snaps needed their over-all condition in the relaxation. OPTIC x 1.3 (we
        // find 51.051).
        Golden{"turn_and_open_2", "turn-and-open-temporal-satisficing/domain.pddl",
               "turn-and-open-temporal-satisficing/instances/instance-2.pddl", 41.039 * 1.3}),
    [](const ::testing::TestParamInfo<Golden>& param) { return std::string(param.param.label); });

TEST(TemporalSearch, UnsolvableAndSyntaxError) {
  const std::string dir = std::string(FLEETPLAN_SHARED_DIR) + "/benchmarks-temporal/rosplan/";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no shared benchmarks at " << dir;
  EXPECT_THROW(
      solve_temporal(ground_temporal(load_temporal_task(
          dir + "test_domain/domain.pddl", dir + "test_domain/test_problem_no_solution.pddl"))),
      Unsolvable);
  EXPECT_THROW(load_temporal_task(dir + "test_domain/domain.pddl",
                                  dir + "test_domain/test_problem_invalid_syntax.pddl"),
               SyntaxError);
}

TEST(TemporalSearch, TimedWindowAndDurationInequality) {
  const LiftedTemporalTask lifted =
      testing::lifted_from_text(testing::kTinyDomain, testing::kTinyProblem);
  const TemporalPlan plan = solve_temporal(ground_temporal(lifted));
  const auto report = validate_temporal_plan(lifted, plan);
  EXPECT_TRUE(report.valid) << report.format() << "\n" << format_temporal_plan(plan);
  // (work) must end inside the window (10, 20) where (open) holds.
  EXPECT_GE(plan.makespan(), 10);
  EXPECT_LE(plan.makespan(), 20);
}

// Required concurrency (IPC 2011 match-cellar in small): a fuse is mended only while a match
// burns, and one match must serve both fuses since there is only one.
TEST(TemporalSearch, RequiredConcurrency) {
  const char* domain = R"(
(define (domain cellar) (:requirements :typing :durative-actions)
  (:types match fuse)
  (:predicates (handfree) (unused ?m - match) (mended ?f - fuse) (light ?m - match))
  (:durative-action light_match :parameters (?m - match)
    :duration (= ?duration 5)
    :condition (at start (unused ?m))
    :effect (and (at start (not (unused ?m))) (at start (light ?m)) (at end (not (light ?m)))))
  (:durative-action mend_fuse :parameters (?f - fuse ?m - match)
    :duration (= ?duration 2)
    :condition (and (at start (handfree)) (over all (light ?m)))
    :effect (and (at start (not (handfree))) (at end (mended ?f)) (at end (handfree)))))
)";
  const char* problem = R"(
(define (problem cellar-1) (:domain cellar)
  (:objects m1 - match f1 f2 - fuse)
  (:init (handfree) (unused m1))
  (:goal (and (mended f1) (mended f2))))
)";
  const LiftedTemporalTask lifted = testing::lifted_from_text(domain, problem);
  const TemporalPlan plan = solve_temporal(ground_temporal(lifted));
  const auto report = validate_temporal_plan(lifted, plan);
  EXPECT_TRUE(report.valid) << report.format() << "\n" << format_temporal_plan(plan);
  ASSERT_EQ(plan.steps.size(), 3u) << format_temporal_plan(plan);
  EXPECT_NEAR(plan.makespan(), 5.0, 1e-6);
}

TEST(TemporalSearch, ExpansionLimit) {
  const LiftedTemporalTask lifted = load_temporal_task(
      testing::repo_file("domains/rosplan-turtlebot/domain.pddl"),
      testing::repo_file("problems/rosplan-turtlebot/initial_state_problem.pddl"));
  const GroundTemporalTask task = ground_temporal(lifted);
  TemporalSearchOptions options;
  options.max_expansions = 3;
  EXPECT_THROW(solve_temporal(task, options), LimitReached);
  // Without the improvement phase the first plan is kept as found, still valid.
  options.max_expansions = 100000;
  options.improvement_expansions = 0;
  TemporalSearchStatistics stats;
  const TemporalPlan plan = solve_temporal(task, options, &stats);
  EXPECT_EQ(stats.improvements, 0);
  EXPECT_TRUE(validate_temporal_plan(lifted, plan).valid);
}

}  // namespace
}  // namespace fleetplan::planner::temporal
