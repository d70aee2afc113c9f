#include "tests/planner/validate/plan_mutations.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace fleetplan::planner::testing {

using Kind = ValidationFailure::Kind;

namespace {

Plan without_cost(const Plan& plan) {
  Plan p = plan;
  p.stated_cost.reset();  // the mutation changes the cost: only executability is in question
  return p;
}

Plan prefix(const Plan& plan, int n) {
  Plan p = without_cost(plan);
  p.steps.resize(n);
  return p;
}

// The mutation left steps 0..k-1 as in a valid plan.
void expect_failure_at_or_after(const LiftedTask& task, const Plan& mutated, int k,
                                MutationStats* stats) {
  const ValidationReport r = validate_plan(task, mutated);
  ++stats->mutations;
  if (r.valid) return;  // the removed step was redundant, or the swapped steps independent
  ++stats->detected;
  ASSERT_TRUE(r.failure.has_value());
  const ValidationFailure& f = *r.failure;
  ASSERT_TRUE(f.kind == Kind::kUnsatisfiedPrecondition || f.kind == Kind::kUnmetGoal)
      << r.format(task);
  if (f.kind == Kind::kUnmetGoal) {
    EXPECT_EQ(r.steps, static_cast<int>(mutated.steps.size()));
    return;
  }
  EXPECT_GE(f.step, k) << r.format(task);
  EXPECT_EQ(r.steps, f.step);
  EXPECT_FALSE(f.details.empty());
  ValidateOptions executable_only;
  executable_only.check_goal = false;
  EXPECT_TRUE(validate_plan(task, prefix(mutated, f.step), executable_only).valid)
      << "the steps before the reported failure must be executable";
  const ValidationReport upto = validate_plan(task, prefix(mutated, f.step + 1), executable_only);
  ASSERT_TRUE(upto.failure.has_value());
  EXPECT_EQ(upto.failure->step, f.step);
  EXPECT_EQ(upto.failure->details, f.details);
}

void expect_failure_at(const LiftedTask& task, const Plan& mutated, int k, Kind kind) {
  const ValidationReport r = validate_plan(task, mutated);
  ASSERT_TRUE(r.failure.has_value()) << "mutated plan accepted";
  EXPECT_EQ(r.failure->kind, kind) << r.format(task);
  EXPECT_EQ(r.failure->step, k) << r.format(task);
  EXPECT_EQ(r.failure->where.line, mutated.steps[k].where.line);
}

}  // namespace

Plan remove_step(const Plan& plan, int k) {
  Plan p = without_cost(plan);
  p.steps.erase(p.steps.begin() + k);
  return p;
}

Plan swap_steps(const Plan& plan, int k) {
  Plan p = without_cost(plan);
  std::swap(p.steps[k], p.steps[k + 1]);
  return p;
}

Plan with_action(const Plan& plan, int k, const std::string& action) {
  Plan p = without_cost(plan);
  p.steps[k].action = action;
  return p;
}

Plan with_argument(const Plan& plan, int k, int arg, const std::string& object) {
  Plan p = without_cost(plan);
  p.steps[k].args[arg] = object;
  return p;
}

void check_mutations(const LiftedTask& task, const Plan& plan, MutationStats* stats) {
  const int n = static_cast<int>(plan.steps.size());
  if (n == 0) return;
  const int mid = n / 2;

  for (int k : {0, mid, n - 1}) {
    SCOPED_TRACE("step " + std::to_string(k) + " removed");
    expect_failure_at_or_after(task, remove_step(plan, k), k, stats);
  }
  for (int k : {0, mid}) {
    if (k + 1 >= n || plan.steps[k].to_string() == plan.steps[k + 1].to_string()) continue;
    SCOPED_TRACE("steps " + std::to_string(k) + " and " + std::to_string(k + 1) + " swapped");
    expect_failure_at_or_after(task, swap_steps(plan, k), k, stats);
  }
  {
    SCOPED_TRACE("unknown action at step " + std::to_string(mid));
    expect_failure_at(task, with_action(plan, mid, "no-such-action"), mid, Kind::kUnknownAction);
  }
  // Wrong arguments: at the first step from the middle on that has any.
  for (int k = mid; k < n; ++k) {
    if (plan.steps[k].args.empty()) continue;
    SCOPED_TRACE("wrong argument at step " + std::to_string(k));
    expect_failure_at(task, with_argument(plan, k, 0, "no-such-object"), k, Kind::kUnknownObject);
    Plan longer = without_cost(plan);
    longer.steps[k].args.push_back(plan.steps[k].args[0]);
    expect_failure_at(task, longer, k, Kind::kWrongArity);
    const Action& action = task.actions[task.find_action(plan.steps[k].action)];
    // Another object that fits: the step may still apply (then a later step or the goal fails,
    // or the plan still works), but never anything before k.
    for (std::size_t o = 0; o < task.objects.size(); ++o) {
      const auto& types = action.parameters[0].types;
      if (task.objects[o].name == plan.steps[k].args[0]) continue;
      if (!types.empty() && !task.fits(static_cast<int>(o), types)) continue;
      expect_failure_at_or_after(task, with_argument(plan, k, 0, task.objects[o].name), k, stats);
      break;
    }
    for (std::size_t o = 0; o < task.objects.size(); ++o) {
      const auto& types = action.parameters[0].types;
      if (types.empty() || task.fits(static_cast<int>(o), types)) continue;
      expect_failure_at(task, with_argument(plan, k, 0, task.objects[o].name), k, Kind::kWrongType);
      break;
    }
    break;
  }
}

}  // namespace fleetplan::planner::testing
