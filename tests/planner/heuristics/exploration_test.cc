// The relaxed exploration stopped at the last goal (what h^add, h^max and h^FF use) agrees with
// the full exploration on everything those heuristics read: the goal cost, and the cost and
// supporter of every proposition that costs no more than the most expensive goal.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "planner/heuristics/relaxation_heuristic.h"
#include "tests/planner/heuristics/test_tasks.h"

namespace fleetplan::planner {
namespace {

using Combine = RelaxationExploration::Combine;

void expect_same_as_full(const GroundTask& task, const std::vector<FactId>& facts, Combine combine,
                         CostType cost_type) {
  std::vector<StateWord> words(std::max(1, words_for_facts(task.num_facts())), 0);
  for (FactId f : facts) set_bit(words, f);
  const StateView state(words);
  RelaxationExploration full(task, cost_type), stopped(task, cost_type);
  const int goal_cost = full.explore(state, combine, false);
  ASSERT_EQ(stopped.explore(state, combine, true), goal_cost);
  int max_goal = 0;
  for (PropId g : full.relaxed().goal()) max_goal = std::max(max_goal, full.prop_cost(g));
  int compared = 0;
  for (PropId p = 0; p < full.relaxed().num_props(); ++p) {
    if (full.prop_cost(p) > max_goal) continue;
    EXPECT_EQ(stopped.prop_cost(p), full.prop_cost(p)) << "proposition " << p;
    EXPECT_EQ(stopped.supporter(p), full.supporter(p)) << "proposition " << p;
    ++compared;
  }
  EXPECT_GT(compared, 0);
}

TEST(RelaxationExploration, StoppingAtTheGoalsKeepsWhatHeuristicsRead) {
  const GroundTask transport = testing::transport_task(4);
  for (Combine combine : {Combine::kSum, Combine::kMax}) {
    expect_same_as_full(transport, transport.initial_state, combine, CostType::kOne);
    expect_same_as_full(transport, transport.initial_state, combine, CostType::kNormal);
  }
  const GroundTask diamond = testing::diamond_task();
  expect_same_as_full(diamond, diamond.initial_state, Combine::kSum, CostType::kNormal);
  expect_same_as_full(diamond, {0, 1}, Combine::kMax, CostType::kNormal);
}

// Stopping early leaves propositions beyond the goals unexplored: the next exploration from
// another state must not see them (the queue and the per-operator counters are reset).
TEST(RelaxationExploration, RepeatedExplorationsAreIndependent) {
  const GroundTask task = testing::transport_task(3);
  RelaxationExploration reused(task, CostType::kOne);
  std::vector<StateWord> init(std::max(1, words_for_facts(task.num_facts())), 0);
  for (FactId f : task.initial_state) set_bit(init, f);
  const int first = reused.explore(StateView(init), Combine::kSum, true);
  const std::vector<StateWord> none(init.size(), 0);
  EXPECT_EQ(reused.explore(StateView(none), Combine::kSum, true), kRelaxedInfinity);
  EXPECT_EQ(reused.explore(StateView(init), Combine::kSum, true), first);
  RelaxationExploration fresh(task, CostType::kOne);
  EXPECT_EQ(fresh.explore(StateView(init), Combine::kSum, false), first);
}

// Fast Downward's simplification: an achiever of a proposition is dropped when another one adds
// it for no more cost from a subset of its precondition. parcprinter's merger: a sheet leaves it
// either turned over or with the same side up; the second needs less and so supports the exit,
// although "merge" comes first in the order of names.
TEST(RelaxationExploration, DominatedEffectsNeverSupport) {
  testing::TaskBuilder b;
  const FactId ramp = b.fact("at-ramp"), up = b.fact("face-up"), down = b.fact("face-down"),
               exit = b.fact("at-exit");
  b.op("merge", {ramp, up}, {exit, down}, {ramp, up});
  const OperatorId keep = b.op("merge-keep", {ramp}, {exit}, {ramp});
  b.op("merge-twin", {ramp}, {exit}, {ramp});  // keep's duplicate, later by name
  b.op("lift", {}, {exit}, {}, 5);  // needs less, but costs more
  b.set_action_costs(true);
  b.init({ramp, up});
  b.goal({exit});
  const GroundTask task = b.build();

  const RelaxedTask relaxed(task, CostType::kNormal);
  const std::vector<char> dominated = dominated_effects(relaxed);
  std::vector<std::string> kept, dropped;
  for (const RelaxedOperator& op : relaxed.ops()) {
    for (int k = op.eff_begin; k < op.eff_end; ++k) {
      const FactId fact = relaxed.eff_begin(op)[k - op.eff_begin];
      const std::string entry = task.operators[op.op].name + " " + task.facts[fact].name;
      (dominated[k] ? dropped : kept).push_back(entry);
    }
  }
  EXPECT_EQ(kept, (std::vector<std::string>{"(lift) (at-exit)", "(merge) (face-down)",
                                            "(merge-keep) (at-exit)"}));
  EXPECT_EQ(dropped,
            (std::vector<std::string>{"(merge) (at-exit)", "(merge-twin) (at-exit)"}));

  std::vector<StateWord> words(1, 0);
  for (FactId f : task.initial_state) set_bit(words, f);
  const StateView state(words);
  RelaxationExploration exploration(task, CostType::kNormal);
  EXPECT_EQ(exploration.explore(state, Combine::kSum), 1);
  EXPECT_EQ(relaxed.ops()[exploration.supporter(exit)].op, keep);
  EXPECT_EQ(exploration.prop_cost(down), 1);  // merge still fires for its other effect
  FFHeuristic ff(task, CostType::kNormal);
  std::vector<OperatorId> preferred;
  EXPECT_EQ(ff.compute(state, 0, &preferred), 1);
  EXPECT_EQ(preferred, std::vector<OperatorId>{keep});
}

}  // namespace
}  // namespace fleetplan::planner
