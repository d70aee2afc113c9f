#include "planner/temporal/reschedule.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <numeric>
#include <set>

#include "planner/ground/grounder.h"
#include "planner/pddl/front_end.h"
#include "test_util.h"

namespace fleetplan::planner::temporal {
namespace {

GroundOperator op(const std::string& name, std::vector<FactId> pre, std::vector<FactId> add,
                  std::vector<FactId> del = {}) {
  GroundOperator o;
  o.name = name;
  o.precondition.pos = std::move(pre);
  for (FactId f : add) o.effects.push_back({{}, f, true});
  for (FactId f : del) o.effects.push_back({{}, f, false});
  return o;
}

// Facts x, y, z; loading x and y is independent, shipping needs both, cleaning deletes x (which
// shipping read) so it must wait for the shipping.
GroundTask ship_task() {
  GroundTask t;
  for (const char* name : {"(x)", "(y)", "(z)"}) t.facts.push_back({name, -1, {}, false});
  t.operators = {op("(load x)", {}, {0}), op("(load y)", {}, {1}), op("(ship)", {0, 1}, {2}),
                 op("(clean)", {}, {}, {0})};
  t.goal.pos = {2};
  return t;
}

TEST(Reschedule, IndependentStepsOverlapAndDependentOnesWait) {
  const GroundTask t = ship_task();
  const Schedule s =
      reschedule(t, {0, 1, 2, 3}, {3, 5, 2, 1}, {.separation = 0, .transitive_reduction = true});
  ASSERT_EQ(s.steps.size(), 4u);
  EXPECT_DOUBLE_EQ(s.steps[0].start, 0);
  EXPECT_DOUBLE_EQ(s.steps[1].start, 0);  // not after (load x)
  EXPECT_DOUBLE_EQ(s.steps[2].start, 5);  // after the longer load
  EXPECT_DOUBLE_EQ(s.steps[3].start, 7);  // after (ship), which read (x)
  EXPECT_DOUBLE_EQ(s.makespan, 8);
  EXPECT_DOUBLE_EQ(s.sequential_makespan, 11);
  EXPECT_EQ(s.steps[2].after, (std::vector<int>{0, 1}));
  // (clean) follows (load x) too, but through (ship): the reduction drops that ordering.
  EXPECT_EQ(s.steps[3].after, (std::vector<int>{2}));
  const Schedule full =
      reschedule(t, {0, 1, 2, 3}, {3, 5, 2, 1}, {.separation = 0, .transitive_reduction = false});
  EXPECT_EQ(full.steps[3].after, (std::vector<int>{0, 2}));
  EXPECT_DOUBLE_EQ(full.makespan, s.makespan);
}

TEST(Reschedule, SeparationSpacesDependentSteps) {
  const Schedule s = reschedule(ship_task(), {0, 1, 2}, {3, 5, 2},
                                {.separation = 0.001, .transitive_reduction = true});
  EXPECT_NEAR(s.steps[2].start, 5.001, 1e-9);
  EXPECT_NEAR(s.makespan, 7.001, 1e-9);
  const std::string text = format_temporal_plan(to_temporal_plan(ship_task(), s));
  EXPECT_NE(text.find("5.001: (ship)  [2.000]"), std::string::npos) << text;
}

TEST(Reschedule, RejectsMismatchedDurations) {
  EXPECT_THROW(reschedule(ship_task(), {0, 1}, {1}), std::invalid_argument);
  EXPECT_THROW(reschedule(ship_task(), {0}, {-1}), std::invalid_argument);
}

// Applies the steps in the order of their start times - ties in reverse plan order, a
// linearisation as far from the plan's as the schedule allows - and checks every
// precondition and the goal.
bool executes_in_start_order(const GroundTask& t, const Schedule& s) {
  std::vector<int> order(s.steps.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return s.steps[a].start != s.steps[b].start ? s.steps[a].start < s.steps[b].start : a > b;
  });
  std::set<FactId> state(t.initial_state.begin(), t.initial_state.end());
  const auto holds = [&](const Condition& c) {
    return std::all_of(c.pos.begin(), c.pos.end(), [&](FactId f) { return state.count(f); }) &&
           std::none_of(c.neg.begin(), c.neg.end(), [&](FactId f) { return state.count(f); });
  };
  for (int i : order) {
    const GroundOperator& o = t.operators[s.steps[i].op];
    if (!holds(o.precondition)) return false;
    std::vector<FactId> adds, dels;
    for (const GroundEffect& e : o.effects) {
      if (holds(e.condition)) (e.is_add ? adds : dels).push_back(e.fact);
    }
    for (FactId f : dels) state.erase(f);
    for (FactId f : adds) state.insert(f);
  }
  return holds(t.goal);
}

TEST(Reschedule, GripperPlanStaysValidAndGetsShorter) {
  const GroundTask t =
      ground(pddl::load_task(testing::repo_file("domains/gripper/domain.pddl"),
                             testing::repo_file("problems/gripper/prob01.pddl"), {}, nullptr));
  std::ifstream in(testing::repo_file("problems/gripper/prob01.plan"));
  std::vector<OperatorId> plan;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] != '(') continue;
    const auto it = std::find_if(t.operators.begin(), t.operators.end(),
                                 [&](const GroundOperator& o) { return o.name == line; });
    ASSERT_NE(it, t.operators.end()) << line;
    plan.push_back(static_cast<OperatorId>(it - t.operators.begin()));
  }
  ASSERT_FALSE(plan.empty());
  const Schedule s = reschedule(t, plan, std::vector<double>(plan.size(), 1.0));
  EXPECT_TRUE(executes_in_start_order(t, s));
  // Both grippers pick and drop at once: well under the sequential makespan.
  EXPECT_LT(s.makespan, 0.8 * s.sequential_makespan)
      << s.makespan << " vs " << s.sequential_makespan;
}

}  // namespace
}  // namespace fleetplan::planner::temporal
