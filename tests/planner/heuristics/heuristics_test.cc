// Heuristic values on tiny tasks, worked out by hand (see test_tasks.h for the diamond task).
#include <gtest/gtest.h>

#include <algorithm>

#include "planner/heuristics/landmark_count.h"
#include "planner/heuristics/lm_cut.h"
#include "planner/heuristics/relaxation_heuristic.h"
#include "planner/heuristics/simple_heuristics.h"
#include "tests/planner/heuristics/test_tasks.h"

namespace fleetplan::planner {
namespace {

using testing::TaskBuilder;

// Packs a set of facts into words, as search does.
struct PackedState {
  PackedState(const GroundTask& task, const std::vector<FactId>& facts)
      : words(std::max(1, words_for_facts(task.num_facts())), 0) {
    for (FactId f : facts) set_bit(words, f);
  }
  StateView view() const { return StateView(words); }
  std::vector<StateWord> words;
};

int eval(Heuristic& h, const GroundTask& task, const std::vector<FactId>& facts,
         std::vector<OperatorId>* preferred = nullptr) {
  const PackedState s(task, facts);
  return h.compute(s.view(), 0, preferred);
}

// Diamond: h^max(s) = max(g1 = 1+3, g2 = max(1,2)+1) = 4.
TEST(RelaxationHeuristics, MaxOnDiamond) {
  const GroundTask task = testing::diamond_task();
  MaxHeuristic h(task, CostType::kNormal);
  EXPECT_EQ(eval(h, task, {0}), 4);
  EXPECT_EQ(eval(h, task, {0, 1}), 3);  // a true: g1 = 3, g2 = b + 1 = 3
  EXPECT_EQ(eval(h, task, {3, 4}), 0);
}

// h^add(s) = g1 (1+3) + g2 ((1+2)+1) = 8: a is counted twice.
TEST(RelaxationHeuristics, AddOnDiamond) {
  const GroundTask task = testing::diamond_task();
  AdditiveHeuristic h(task, CostType::kNormal);
  EXPECT_EQ(eval(h, task, {0}), 8);
  EXPECT_EQ(eval(h, task, {0, 1}), 6);
  AdditiveHeuristic unit(task, CostType::kOne);
  EXPECT_EQ(eval(unit, task, {0}), 5);  // g1 = 2, g2 = (1+1)+1
}

// h^FF(s) = cost of the relaxed plan {o1, o2, o3, o4} = 7, each operator once.
TEST(RelaxationHeuristics, FFOnDiamondWithPreferredOperators) {
  const GroundTask task = testing::diamond_task();
  FFHeuristic h(task, CostType::kNormal);
  std::vector<OperatorId> preferred;
  EXPECT_EQ(eval(h, task, {0}, &preferred), 7);
  std::sort(preferred.begin(), preferred.end());
  EXPECT_EQ(preferred, (std::vector<OperatorId>{0, 1}));  // o1 and o2 are applicable
  preferred.clear();
  EXPECT_EQ(eval(h, task, {0, 1}, &preferred), 6);
  EXPECT_EQ(preferred, (std::vector<OperatorId>{1, 2}));  // o2 and o3
  FFHeuristic unit(task, CostType::kOne);
  EXPECT_EQ(eval(unit, task, {0}), 4);
}

// LM-cut: cuts {o3} (3), {o4} (1), {o2} (2), {o1} (1): 7 = h*, more than h^max.
TEST(LmCut, DiamondIsPerfect) {
  const GroundTask task = testing::diamond_task();
  LmCutHeuristic h(task, CostType::kNormal);
  EXPECT_EQ(eval(h, task, {0}), 7);
  EXPECT_EQ(eval(h, task, {0, 1}), 6);
  EXPECT_EQ(eval(h, task, {3, 4}), 0);
}

// One operator (cost 5) with two conditional effects: paying it once keeps LM-cut and h^max
// admissible (5), while h^add counts the operator for each goal.
TEST(LmCut, ConditionalEffectsArePaidOnce) {
  TaskBuilder b;
  const FactId p = b.fact("p"), x = b.fact("x"), y = b.fact("y");
  const OperatorId o = b.op("o", {}, {}, {}, 5);
  b.conditional_effect(o, {p}, x, true);
  b.conditional_effect(o, {p}, y, true);
  b.init({p});
  b.goal({x, y});
  const GroundTask task = b.build();
  LmCutHeuristic lmcut(task, CostType::kNormal);
  MaxHeuristic hmax(task, CostType::kNormal);
  AdditiveHeuristic hadd(task, CostType::kNormal);
  FFHeuristic hff(task, CostType::kNormal);
  EXPECT_EQ(eval(lmcut, task, {p}), 5);
  EXPECT_EQ(eval(hmax, task, {p}), 5);
  EXPECT_EQ(eval(hadd, task, {p}), 10);
  EXPECT_EQ(eval(hff, task, {p}), 5);
  EXPECT_EQ(eval(lmcut, task, {}), kDeadEnd);  // without p no effect ever fires
}

// A derived goal d <- a & b: axioms are free relaxed operators.
TEST(RelaxationHeuristics, AxiomsCostNothing) {
  TaskBuilder b;
  const FactId a = b.fact("a"), bb = b.fact("b"), d = b.fact("d", true);
  b.op("oa", {}, {a});
  b.op("ob", {}, {bb});
  b.axiom(d, {a, bb}, {}, 0);
  b.init({});
  b.goal({d});
  const GroundTask task = b.build();
  MaxHeuristic hmax(task, CostType::kNormal);
  AdditiveHeuristic hadd(task, CostType::kNormal);
  FFHeuristic hff(task, CostType::kNormal);
  LmCutHeuristic lmcut(task, CostType::kNormal);
  EXPECT_EQ(eval(hmax, task, {}), 1);
  EXPECT_EQ(eval(hadd, task, {}), 2);
  EXPECT_EQ(eval(hff, task, {}), 2);
  EXPECT_EQ(eval(lmcut, task, {}), 2);
  EXPECT_EQ(eval(hff, task, {a, bb, d}), 0);
}

// Negative preconditions are relaxed away: h^FF = 1 although the real plan needs 2 steps.
// "not q" is a proposition of the relaxation, added by what deletes q (as FD's binary
// variables): reach needs it, so the relaxed plan is clear, reach (2), and clear - applicable -
// is preferred; where q is false reach alone (1) is preferred.
TEST(RelaxationHeuristics, NegativePreconditionsAreAchievedByDeletes) {
  TaskBuilder b;
  const FactId q = b.fact("q"), g = b.fact("g");
  const OperatorId reach = b.op("reach", {}, {g}, {}, 1, {q});
  const OperatorId clear = b.op("clear", {q}, {}, {q});
  b.init({q});
  b.goal({g});
  const GroundTask task = b.build();
  FFHeuristic hff(task, CostType::kNormal);
  AdditiveHeuristic hadd(task, CostType::kNormal);
  MaxHeuristic hmax(task, CostType::kNormal);
  std::vector<OperatorId> preferred;
  EXPECT_EQ(eval(hff, task, {q}, &preferred), 2);
  EXPECT_EQ(preferred, (std::vector<OperatorId>{clear}));
  EXPECT_EQ(eval(hadd, task, {q}), 2);
  EXPECT_EQ(eval(hmax, task, {q}), 2);
  preferred.clear();
  EXPECT_EQ(eval(hff, task, {}, &preferred), 1);
  EXPECT_EQ(preferred, (std::vector<OperatorId>{reach}));
}

TEST(RelaxationHeuristics, UnreachableGoalIsDeadEnd) {
  TaskBuilder b;
  const FactId a = b.fact("a"), g = b.fact("g");
  b.op("o", {a}, {a});
  b.init({a});
  b.goal({g});
  const GroundTask task = b.build();
  MaxHeuristic hmax(task, CostType::kNormal);
  AdditiveHeuristic hadd(task, CostType::kNormal);
  FFHeuristic hff(task, CostType::kNormal);
  LmCutHeuristic lmcut(task, CostType::kNormal);
  LandmarkCountHeuristic lm(task, CostType::kOne);
  EXPECT_EQ(eval(hmax, task, {a}), kDeadEnd);
  EXPECT_EQ(eval(hadd, task, {a}), kDeadEnd);
  EXPECT_EQ(eval(hff, task, {a}), kDeadEnd);
  EXPECT_EQ(eval(lmcut, task, {a}), kDeadEnd);
  EXPECT_EQ(eval(lm, task, {a}), kDeadEnd);
  EXPECT_FALSE(lm.graph().goal_reachable());
}

TEST(SimpleHeuristics, BlindAndGoalCount) {
  const GroundTask task = testing::diamond_task();
  BlindHeuristic blind(task, CostType::kNormal);
  GoalCountHeuristic goal_count(task);
  EXPECT_EQ(eval(blind, task, {0}), 1);  // the cheapest operator
  EXPECT_EQ(eval(blind, task, {3, 4}), 0);
  EXPECT_EQ(eval(goal_count, task, {0}), 2);
  EXPECT_EQ(eval(goal_count, task, {3}), 1);
  EXPECT_EQ(eval(goal_count, task, {3, 4}), 0);
}

TEST(CostTypes, PlusOneOnlyForTasksWithCosts) {
  const GroundTask costs = testing::diamond_task();
  EXPECT_EQ(adjusted_cost(costs, costs.operators[1], CostType::kPlusOne), 3);
  EXPECT_EQ(adjusted_cost(costs, costs.operators[1], CostType::kOne), 1);
  const GroundTask unit = testing::transport_task(1);
  EXPECT_EQ(adjusted_cost(unit, unit.operators[0], CostType::kPlusOne), 1);
}

}  // namespace
}  // namespace fleetplan::planner
