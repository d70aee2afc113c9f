// Fast Downward's variable and operator order (planner/ground/variable_order.h) on tasks small
// enough to work out by hand.
#include <gtest/gtest.h>

#include "planner/ground/variable_order.h"
#include "tests/planner/heuristics/test_tasks.h"

namespace fleetplan::planner {
namespace {

using testing::TaskBuilder;

// A truck between a and b and a package it carries. Names sort the package's variable first;
// the causal graph (truck location -> package location, through load and unload) puts the
// truck first. "a-load" sorts before "drive-*" by name, but its precondition variables
// [truck, package] come after the drives' [truck].
TEST(VariableOrder, CausesComeBeforeEffectsAndShorterPreconditionsFirst) {
  TaskBuilder b;
  const FactId pkg_a = b.fact("at-pkg a"), pkg_b = b.fact("at-pkg b"), pkg_t = b.fact("in-pkg t");
  const FactId truck_a = b.fact("at-truck a"), truck_b = b.fact("at-truck b");
  const OperatorId load = b.op("a-load", {truck_a, pkg_a}, {pkg_t}, {pkg_a});
  const OperatorId unload = b.op("a-unload", {truck_b, pkg_t}, {pkg_b}, {pkg_t});
  const OperatorId drive_ba = b.op("drive b a", {truck_b}, {truck_a}, {truck_b});
  const OperatorId drive_ab = b.op("drive a b", {truck_a}, {truck_b}, {truck_a});
  b.init({truck_a, pkg_a});
  b.goal({pkg_b});
  GroundTask task = b.build();
  task.mutex_groups = {{pkg_a, pkg_b, pkg_t}, {truck_a, truck_b}};

  const TieBreakingOrder order = fast_downward_order(task);
  // One variable per group: equal ranks inside, the truck's first.
  EXPECT_EQ(order.fact_rank[pkg_a], order.fact_rank[pkg_t]);
  EXPECT_EQ(order.fact_rank[truck_a], order.fact_rank[truck_b]);
  EXPECT_LT(order.fact_rank[truck_a], order.fact_rank[pkg_a]);

  EXPECT_LT(order.name_rank[load], order.name_rank[drive_ab]);
  EXPECT_LT(order.name_rank[drive_ab], order.name_rank[drive_ba]);
  // Successor generator order: [truck] before [truck, package]; names among equals.
  EXPECT_LT(order.operator_rank[drive_ab], order.operator_rank[drive_ba]);
  EXPECT_LT(order.operator_rank[drive_ba], order.operator_rank[load]);
  EXPECT_LT(order.operator_rank[load], order.operator_rank[unload]);
}

// Two binary variables that cause each other form one strongly connected component; inside it
// the goal variable goes last whatever the names say.
TEST(VariableOrder, GoalVariablesComeLastInACycle) {
  for (const bool goal_x : {true, false}) {
    TaskBuilder b;
    const FactId x = b.fact("x"), y = b.fact("y");
    b.op("make-y", {x}, {y});
    b.op("make-x", {y}, {x});
    b.init({x});
    b.goal({goal_x ? x : y});
    const TieBreakingOrder order = fast_downward_order(b.build());
    if (goal_x) {
      EXPECT_LT(order.fact_rank[y], order.fact_rank[x]);
    } else {
      EXPECT_LT(order.fact_rank[x], order.fact_rank[y]);
    }
  }
}

// Facts in no mutex group are binary variables of their own; derived facts come after all
// basic ones.
TEST(VariableOrder, UngroupedFactsAreVariablesOfTheirOwnAndDerivedOnesLast) {
  TaskBuilder b;
  const FactId d = b.fact("a-derived", true), p = b.fact("p"), q = b.fact("q");
  b.op("set-q", {p}, {q});
  b.axiom(d, {q}, {}, 0);
  b.init({p});
  b.goal({d});
  const TieBreakingOrder order = fast_downward_order(b.build());
  EXPECT_NE(order.fact_rank[p], order.fact_rank[q]);
  EXPECT_LT(order.fact_rank[p], order.fact_rank[q]);  // p -> q in the causal graph
  EXPECT_GT(order.fact_rank[d], order.fact_rank[q]);
}

}  // namespace
}  // namespace fleetplan::planner
