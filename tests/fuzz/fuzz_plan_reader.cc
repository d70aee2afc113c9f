// Fuzzes the plan reader and the validator: read_plan, then validate_plan against the bundled
// task whose actions the plan's first step names (a mutated gripper plan is checked on the
// gripper task, so the validator's deeper paths run), falling back to the first bundled task.
// The report is formatted too (its code indexes the failure's details), and a valid report
// must agree with the cost the plan states.
//
// Seeds: the .plan files of problems/ (.ci/fuzz copies them at run time).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "planner/validate/plan_reader.h"
#include "planner/validate/validator.h"
#include "tests/fuzz/fuzz_support.h"

namespace planner = fleetplan::planner;
namespace fuzz = fleetplan::fuzz;

namespace {

const planner::LiftedTask& task_for(const planner::Plan& plan) {
  const auto& tasks = fuzz::bundled_tasks();
  if (!plan.steps.empty()) {
    for (const auto& t : tasks) {
      for (const auto& action : t.task.actions) {
        if (action.name == plan.steps.front().action) return t.task;
      }
    }
  }
  return tasks.front().task;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)fuzz::bundled_tasks();  // build them before the first input, not during it
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::expect_only_input_errors([&] {
    const planner::Plan plan = planner::read_plan(fuzz::as_text(data, size), "fuzz.plan");
    for (const auto& step : plan.steps) (void)step.to_string();
    const planner::LiftedTask& task = task_for(plan);
    const planner::ValidationReport report = planner::validate_plan(task, plan);
    (void)report.format(task);
    // An oracle beyond "no crash": a valid plan's stated cost is its computed cost.
    if (report.valid && plan.stated_cost &&
        !(std::fabs(*plan.stated_cost - report.cost) <= 1e-6 * std::max(1.0, report.cost))) {
      std::fprintf(stderr, "validator accepted stated cost %g for computed cost %g\n",
                   *plan.stated_cost, report.cost);
      std::abort();
    }
  });
  return 0;
}
