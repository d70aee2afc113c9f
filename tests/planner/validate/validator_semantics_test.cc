// The validator's semantics: conditional and universal effects, add-after-delete, quantified
// preconditions, derived predicates and action costs, on hand-built tasks.
#include <gtest/gtest.h>

#include "planner/validate/axiom_evaluator.h"
#include "planner/validate/formula_printer.h"
#include "planner/validate/validator.h"
#include "tests/planner/task_builder.h"

namespace fleetplan::planner {
namespace {

using namespace fleetplan::planner::testing;
using Kind = ValidationFailure::Kind;

ValidationReport run(const LiftedTask& task, std::string_view plan_text) {
  return validate_plan(task, read_plan(plan_text, "t.plan"));
}

// Miconic-like: stopping at a floor serves every boarded passenger whose destination it is.
struct Lift {
  LiftedTask task;
  int served = 0;
};
Lift lift() {
  TaskBuilder t;
  const int floor = t.type("floor"), passenger = t.type("passenger");
  const int f0 = t.object("f0", floor), f1 = t.object("f1", floor);
  const int p0 = t.object("p0", passenger), p1 = t.object("p1", passenger),
            p2 = t.object("p2", passenger);
  const int at = t.predicate("lift-at", {floor}), boarded = t.predicate("boarded", {passenger}),
            destin = t.predicate("destin", {passenger, floor}),
            served = t.predicate("served", {passenger});
  t.action("move", {var("?from", 0, {floor}), var("?to", 1, {floor})}, atom(at, {V(0)}),
           {del(at, {V(0)}), add(at, {V(1)})});
  // (forall (?p - passenger) (when (and (boarded ?p) (destin ?p ?f))
  //                                 (and (served ?p) (not (boarded ?p)))))
  const Formula cond = conj({atom(boarded, {V(1)}), atom(destin, {V(1), V(0)})});
  t.action("stop", {var("?f", 0, {floor})}, atom(at, {V(0)}),
           {add(served, {V(1)}, cond, {var("?p", 1, {passenger})}),
            del(boarded, {V(1)}, cond, {var("?p", 1, {passenger})})},
           2);
  t.init(at, {f0});
  for (int p : {p0, p1, p2}) t.init(boarded, {p});
  t.init(destin, {p0, f1});
  t.init(destin, {p1, f1});
  t.init(destin, {p2, f0});
  t.goal(forall({var("?p", 0, {passenger})}, atom(served, {V(0)})));
  return {t.build(), served};
}

TEST(ValidatorSemantics, ConditionalForallEffects) {
  const Lift l = lift();
  ValidationReport r = run(l.task, "(move f0 f1)\n(stop f1)\n");
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->kind, Kind::kUnmetGoal);
  // p0 and p1 were served at f1; p2 is still aboard. The quantified goal is printed whole.
  EXPECT_EQ(r.failure->details,
            (std::vector<std::string>{"(forall (?p - passenger) (served ?p))"}));
  r = run(l.task, "(move f0 f1)\n(stop f1)\n(move f1 f0)\n(stop f0)\n");
  EXPECT_TRUE(r.valid) << r.format(l.task);
  // Stopping at f0 first serves only p2.
  EXPECT_FALSE(run(l.task, "(stop f0)\n(move f0 f1)\n").valid);
  EXPECT_TRUE(run(l.task, "(stop f0)\n(move f0 f1)\n(stop f1)\n").valid);
}

// Switches: `flip` toggles a lamp through two conditional effects, which must both see the state
// before the action; `reset` adds and deletes the same atom, and the add wins.
LiftedTask lamp() {
  TaskBuilder t;
  const int on = t.predicate("on");
  const int ticked = t.predicate("ticked");
  t.action("flip", {}, {}, {add(on, {}, neg(atom(on, {}))), del(on, {}, atom(on, {}))});
  t.action("reset", {}, {}, {del(on, {}), add(on, {}), add(ticked, {})});
  t.goal(atom(on, {}));
  return t.build();
}

TEST(ValidatorSemantics, EffectConditionsSeeTheOldState) {
  const LiftedTask task = lamp();
  EXPECT_TRUE(run(task, "(flip)\n").valid);
  EXPECT_FALSE(run(task, "(flip)\n(flip)\n").valid);
  EXPECT_TRUE(run(task, "(flip)\n(flip)\n(flip)\n").valid);
}

TEST(ValidatorSemantics, AddWinsOverDelete) {
  const LiftedTask task = lamp();
  EXPECT_TRUE(run(task, "(reset)\n").valid);
  EXPECT_TRUE(run(task, "(flip)\n(reset)\n").valid);
}

// A graph with derived reachability, and `isolated` defined by negation of it (stratum 2).
struct Graph {
  LiftedTask task;
  int reach = 0, isolated = 0;
};
Graph graph() {
  TaskBuilder t;
  const int n1 = t.object("n1"), n2 = t.object("n2"), n3 = t.object("n3"), n4 = t.object("n4");
  const int edge = t.predicate("edge", {0, 0}), at = t.predicate("at", {0});
  const int reach = t.predicate("reach", {0, 0}, true);
  const int isolated = t.predicate("isolated", {0}, true);
  t.axiom(reach, {var("?x", 0), var("?y", 1)}, atom(edge, {V(0), V(1)}), 2);
  t.axiom(reach, {var("?x", 0), var("?y", 1)},
          exists({var("?z", 2)}, conj({atom(edge, {V(0), V(2)}), atom(reach, {V(2), V(1)})})), 3);
  t.axiom(isolated, {var("?x", 0)}, neg(exists({var("?y", 1)}, atom(reach, {V(0), V(1)}))), 2);
  // (jump ?from ?to): only along a path; (cut ?a ?b) removes an edge.
  t.action("jump", {var("?from", 0), var("?to", 1)},
           conj({atom(at, {V(0)}), atom(reach, {V(0), V(1)})}), {del(at, {V(0)}), add(at, {V(1)})});
  t.action("cut", {var("?a", 0), var("?b", 1)}, atom(edge, {V(0), V(1)}),
           {del(edge, {V(0), V(1)})});
  t.action("finish", {var("?x", 0)}, conj({atom(at, {V(0)}), atom(isolated, {V(0)})}), {});
  t.init(edge, {n1, n2});
  t.init(edge, {n2, n3});
  t.init(edge, {n3, n4});
  t.init(at, {n1});
  t.goal(atom(at, {Term::object(n4)}));
  return {t.build(), reach, isolated};
}

TEST(ValidatorSemantics, DerivedPredicatesAreStratified) {
  const Graph g = graph();
  const std::vector<int> strata = compute_strata(g.task);
  EXPECT_LT(strata[g.reach], strata[g.isolated]);
  FormulaEvaluator eval(g.task);
  LiftedAxiomEvaluator axioms(g.task, eval);
  EXPECT_EQ(axioms.num_strata(), 2);
  AtomSet state = initial_state(g.task);
  axioms.extend(state);
  // 3 edges, reach is their transitive closure (6 pairs), and only n4 is isolated.
  EXPECT_EQ(state.size(), 4u + 6u + 1u);
  EXPECT_TRUE(state.count(GroundAtom{g.reach, {0, 3}}));
  EXPECT_TRUE(state.count(GroundAtom{g.isolated, {3}}));
  EXPECT_FALSE(state.count(GroundAtom{g.isolated, {2}}));
}

TEST(ValidatorSemantics, DerivedPredicatesFollowTheState) {
  const Graph g = graph();
  EXPECT_TRUE(run(g.task, "(jump n1 n4)\n(finish n4)\n").valid);
  const ValidationReport r = run(g.task, "(cut n2 n3)\n(jump n1 n4)\n");
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->kind, Kind::kUnsatisfiedPrecondition);
  EXPECT_EQ(r.failure->step, 1);
  EXPECT_EQ(r.failure->details, (std::vector<std::string>{"(reach n1 n4)"}));
  // After the cut n2 reaches nothing: it became isolated.
  EXPECT_TRUE(run(g.task, "(cut n2 n3)\n(jump n1 n2)\n(finish n2)\n(cut n3 n4)\n").failure->kind ==
              Kind::kUnmetGoal);
  EXPECT_EQ(run(g.task, "(finish n1)\n").failure->details,
            (std::vector<std::string>{"(isolated n1)"}));
}

TEST(ValidatorSemantics, UnstratifiableAxiomsAreRefused) {
  TaskBuilder t;
  t.object("o");
  const int p = t.predicate("p", {0}, true);
  t.axiom(p, {var("?x", 0)}, neg(atom(p, {V(0)})), 1);
  const LiftedTask task = t.build();
  EXPECT_THROW(compute_strata(task), SemanticError);
  EXPECT_THROW(validate_plan(task, Plan{}), SemanticError);
}

// Roads with lengths: (drive ?a ?b) costs (road-length ?a ?b) + 1.
LiftedTask roads(bool with_costs) {
  TaskBuilder t;
  const int a = t.object("a"), b = t.object("b"), c = t.object("c");
  const int at = t.predicate("at", {0});
  const int length = t.function("road-length", 2);
  Action& drive = t.action("drive", {var("?a", 0), var("?b", 1)}, atom(at, {V(0)}),
                           {del(at, {V(0)}), add(at, {V(1)})});
  NumericExpression f{NumericExpression::Kind::kFunction, 0, length, {V(0), V(1)}, {}};
  NumericExpression one{NumericExpression::Kind::kConstant, 1, -1, {}, {}};
  drive.cost = NumericExpression{NumericExpression::Kind::kAdd, 0, -1, {}, {f, one}};
  t.action("wait", {}, {}, {});  // no cost effect: costs 0 under a metric
  t.init(at, {a});
  t.value(length, {a, b}, 10);
  t.value(length, {b, c}, 2.5);
  t.goal(atom(at, {Term::object(c)}));
  LiftedTask task = t.build();
  task.has_action_costs = with_costs;
  task.metric = with_costs ? Metric::kMinimizeTotalCost : Metric::kNone;
  return task;
}

TEST(ValidatorSemantics, ActionCostsFromStaticFunctions) {
  const LiftedTask task = roads(true);
  ValidationReport r = run(task, "(drive a b)\n(wait)\n(drive b c)\n");
  EXPECT_TRUE(r.valid);
  EXPECT_DOUBLE_EQ(r.cost, 14.5);
  EXPECT_EQ(r.format(task), "VALID: 3 steps, cost 14.5");
  EXPECT_TRUE(run(task, "(drive a b)\n(drive b c)\n; cost = 14.5 (general cost)\n").valid);

  r = run(task, "(drive a c)\n");
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->kind, Kind::kUndefinedCost);
  EXPECT_EQ(r.failure->details, (std::vector<std::string>{"(road-length a c)"}));
}

TEST(ValidatorSemantics, UnitCostWithoutAMetric) {
  const LiftedTask task = roads(false);
  const ValidationReport r = run(task, "(drive a b)\n(wait)\n(drive b c)\n");
  EXPECT_TRUE(r.valid);
  EXPECT_DOUBLE_EQ(r.cost, 3);
}

TEST(ValidatorSemantics, CompoundPreconditionsArePrintedWhole) {
  TaskBuilder t;
  const int x = t.object("x"), y = t.object("y");
  const int p = t.predicate("p", {0}), q = t.predicate("q", {0});
  const Formula some_p = exists({var("?o", 1)}, atom(p, {V(1)}));
  t.action("go", {var("?a", 0)},
           conj({disj({atom(p, {V(0)}), atom(q, {V(0)})}), some_p,
                 imply(atom(q, {V(0)}), atom(p, {V(0)})), atom(q, {V(0)})}),
           {add(p, {V(0)})}, 2);
  t.init(q, {y});
  t.goal({});
  (void)x;
  const LiftedTask task = t.build();
  const ValidationReport r = run(task, "(go x)\n");
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->details,
            (std::vector<std::string>{"(or (p x) (q x))", "(exists (?o) (p ?o))", "(q x)"}));
  const ValidationReport r2 = run(task, "(go y)\n");
  ASSERT_TRUE(r2.failure.has_value());
  EXPECT_EQ(r2.failure->details,
            (std::vector<std::string>{"(exists (?o) (p ?o))", "(imply (q y) (p y))"}));
}

}  // namespace
}  // namespace fleetplan::planner
