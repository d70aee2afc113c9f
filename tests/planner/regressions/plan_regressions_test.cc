// Plans that the validator got wrong before their fix (issue 6, tests/fuzz/fuzz_plan_reader).
#include <gtest/gtest.h>

#include <string>

#include "planner/pddl/front_end.h"
#include "planner/validate/plan_reader.h"
#include "planner/validate/validator.h"

namespace fleetplan::planner {
namespace {

LiftedTask light_task() {
  return pddl::build_task(
      "(define (domain light) (:predicates (on))\n"
      "  (:action switch-on :precondition (not (on)) :effect (on)))",
      "light.pddl", "(define (problem p) (:domain light) (:init) (:goal (on)))", "p.pddl", {},
      nullptr);
}

// Was: "; cost = nan" passed the stated-cost check, since every comparison with NaN is false.
TEST(PlanRegressions, NotANumberStatedCostIsAMismatch) {
  const LiftedTask task = light_task();
  for (const std::string cost : {"nan", "-nan", "inf"}) {
    const Plan plan = read_plan("(switch-on)\n; cost = " + cost + "\n", "p.plan");
    const ValidationReport report = validate_plan(task, plan);
    EXPECT_FALSE(report.valid) << cost;
    ASSERT_TRUE(report.failure.has_value()) << cost;
    EXPECT_EQ(report.failure->kind, ValidationFailure::Kind::kCostMismatch) << cost;
    EXPECT_EQ(report.failure->where.line, 2) << cost;
  }
}

TEST(PlanRegressions, TheRightStatedCostStillValidates) {
  const LiftedTask task = light_task();
  const ValidationReport report = validate_plan(task, read_plan("(switch-on)\n; cost = 1\n", "p"));
  EXPECT_TRUE(report.valid) << report.format(task);
}

}  // namespace
}  // namespace fleetplan::planner
