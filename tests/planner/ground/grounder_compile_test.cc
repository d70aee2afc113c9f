// Grounding of compiled constructs (conditional and forall effects, quantified and disjunctive
// preconditions, derived predicates, action costs, goals) in hand-made tasks, each with the
// expected operators and facts worked out by hand.
#include "planner/ground/grounder.h"

#include <gtest/gtest.h>

#include "tests/planner/ground/ground_test_util.h"
#include "tests/planner/ground/sample_tasks.h"
#include "tests/planner/task_builder.h"

namespace fleetplan::planner {
namespace {

using testing::conj;
using testing::cost_task;
using testing::disj;
using testing::effects;
using testing::equals;
using testing::exists;
using testing::fact_names;
using testing::find_operator;
using testing::forall;
using testing::neg;
using testing::operator_names;
using testing::render;
using testing::road_task;
using testing::TaskBuilder;
using testing::v;
using Names = std::vector<std::string>;

TEST(Grounder, ConditionalEffects) {
  TaskBuilder b;
  b.type("room");
  b.objects("room", {"r1", "r2"});
  b.predicate("power", {});
  b.predicate("lit", {"room"});
  b.predicate("wired", {"room"});
  auto r = b.var("?r", 0, "room");
  b.action("toggle", {}, conj({}),
           {b.add("power", {}, neg(b.atom("power", {}))), b.del("power", {}, b.atom("power", {})),
            b.add("lit", {v(r)}, conj({b.atom("wired", {v(r)}), neg(b.atom("power", {}))}), {r})});
  b.init("wired", {"r1"});
  b.goal(b.atom("lit", {b.obj("r1")}));
  const GroundTask t = ground(b.build());
  ASSERT_EQ(t.num_operators(), 1);
  // The static condition (wired r1) disappears, (lit r2) is never reachable.
  EXPECT_EQ(effects(t, t.operators[0]),
            (Names{"+(lit r1) when (not (power))", "+(power) when (not (power))",
                   "-(power) when (power)"}));
}

TEST(Grounder, ForallEffectsSkipUnreachableDeletes) {
  TaskBuilder b;
  b.type("room");
  b.objects("room", {"r1", "r2", "r3"});
  b.predicate("dirty", {"room"});
  auto r = b.var("?r", 0, "room");
  b.action("clean-all", {}, conj({}), {b.del("dirty", {v(r)}, {}, {r})});
  b.init("dirty", {"r1"});
  b.init("dirty", {"r2"});
  b.goal(conj({neg(b.atom("dirty", {b.obj("r1")})), neg(b.atom("dirty", {b.obj("r2")}))}));
  const GroundTask t = ground(b.build());
  ASSERT_EQ(t.num_operators(), 1);
  EXPECT_EQ(effects(t, t.operators[0]), (Names{"-(dirty r1)", "-(dirty r2)"}));
  EXPECT_EQ(render(t, t.goal), "(not (dirty r1)) (not (dirty r2))");
}

TEST(Grounder, UniversalPreconditionBecomesANegatedAxiom) {
  TaskBuilder b;
  b.type("room");
  b.objects("room", {"r1", "r2"});
  b.predicate("clean", {"room"});
  b.predicate("done", {});
  auto r = b.var("?r", 0, "room");
  b.action("wash", {r}, conj({}), {b.add("clean", {v(r)})});
  auto q = b.var("?q", 0, "room");
  b.action("finish", {}, forall({q}, b.atom("clean", {v(q)})), {b.add("done", {})});
  b.goal(b.atom("done", {}));
  const GroundTask t = ground(b.build());
  EXPECT_EQ(operator_names(t), (Names{"(finish)", "(wash r1)", "(wash r2)"}));
  const GroundOperator* finish = find_operator(t, "(finish)");
  ASSERT_NE(finish, nullptr);
  ASSERT_EQ(finish->precondition.neg.size(), 1u);
  const Fact& aux = t.facts[finish->precondition.neg[0]];
  EXPECT_TRUE(aux.is_derived);
  EXPECT_EQ(aux.predicate, -1);  // made up by normalisation: no lifted predicate
  EXPECT_EQ(aux.name.rfind("(new-axiom@", 0), 0u) << aux.name;
  // new-axiom :- (not (clean r1));  new-axiom :- (not (clean r2))
  ASSERT_EQ(t.axioms.size(), 2u);
  Names bodies;
  for (const auto& ax : t.axioms) {
    EXPECT_EQ(ax.head, finish->precondition.neg[0]);
    EXPECT_EQ(ax.layer, 0);
    bodies.push_back(render(t, ax.body));
  }
  std::sort(bodies.begin(), bodies.end());
  EXPECT_EQ(bodies, (Names{"(not (clean r1))", "(not (clean r2))"}));
  EXPECT_EQ(t.num_axiom_layers, 1);
}

TEST(Grounder, ExistentialPreconditionAddsParameters) {
  TaskBuilder b;
  b.type("tool");
  b.type("target");
  b.objects("tool", {"h1", "h2"});
  b.objects("target", {"x1", "x2"});
  b.predicate("has", {"tool"});
  b.predicate("fits", {"tool", "target"});
  b.predicate("done", {"target"});
  auto y = b.var("?y", 0, "tool");
  b.action("take", {y}, conj({}), {b.add("has", {v(y)})});
  auto x = b.var("?x", 0, "target");
  auto z = b.var("?z", 1, "tool");
  b.action("use", {x}, exists({z}, conj({b.atom("has", {v(z)}), b.atom("fits", {v(z), v(x)})})),
           {b.add("done", {v(x)})});
  b.init("fits", {"h1", "x1"});
  b.init("fits", {"h2", "x1"});
  b.init("fits", {"h2", "x2"});
  b.goal(conj({b.atom("done", {b.obj("x1")}), b.atom("done", {b.obj("x2")})}));
  const GroundTask t = ground(b.build());
  // (use x1) exists twice, once per tool, with different preconditions (as in Fast Downward);
  // the name shows the schema's parameters only.
  EXPECT_EQ(operator_names(t),
            (Names{"(take h1)", "(take h2)", "(use x1)", "(use x1)", "(use x2)"}));
  Names pres;
  for (const auto& op : t.operators) {
    if (op.name == "(use x1)") {
      pres.push_back(render(t, op.precondition));
      EXPECT_EQ(op.args.size(), 1u);
    }
  }
  std::sort(pres.begin(), pres.end());
  EXPECT_EQ(pres, (Names{"(has h1)", "(has h2)"}));
}

TEST(Grounder, DisjunctionSplitsOperators) {
  TaskBuilder b;
  b.objects("object", {"l1", "l2", "l3"});
  b.predicate("red", {"object"});
  b.predicate("blue", {"object"});
  b.predicate("painted", {"object"});
  b.predicate("p", {});
  b.predicate("q", {});
  b.predicate("done", {});
  auto x = b.var("?x", 0);
  b.action("paint", {x}, disj({b.atom("red", {v(x)}), b.atom("blue", {v(x)})}),
           {b.add("painted", {v(x)})});
  b.action("act", {}, disj({b.atom("p", {}), b.atom("q", {})}),
           {b.add("done", {}), b.del("p", {}), b.del("q", {})});
  b.init("red", {"l1"});
  b.init("blue", {"l2"});
  b.init("red", {"l2"});
  b.init("p", {});
  b.init("q", {});
  b.goal(conj(
      {b.atom("done", {}), b.atom("painted", {b.obj("l1")}), b.atom("painted", {b.obj("l2")})}));
  const GroundTask t = ground(b.build());
  // (paint l2) is reached through both disjuncts; the copies are identical and merge.
  EXPECT_EQ(operator_names(t), (Names{"(act)", "(act)", "(paint l1)", "(paint l2)"}));
  Names pres;
  for (const auto& op : t.operators) {
    if (op.name == "(act)") pres.push_back(render(t, op.precondition));
  }
  std::sort(pres.begin(), pres.end());
  EXPECT_EQ(pres, (Names{"(p)", "(q)"}));
}

TEST(Grounder, DerivedPredicatesInLayers) {
  TaskBuilder b;
  b.objects("object", {"n1", "n2", "n3"});
  b.predicate("edge", {"object", "object"});
  b.predicate("start", {"object"});
  b.predicate("reach", {"object"}, true);
  b.predicate("isolated", {"object"}, true);
  auto x = b.var("?x", 0), y = b.var("?y", 1);
  b.action("cut", {x, y}, b.atom("edge", {v(x), v(y)}), {b.del("edge", {v(x), v(y)})});
  b.axiom("reach", {x},
          disj({b.atom("start", {v(x)}),
                exists({y}, conj({b.atom("reach", {v(y)}), b.atom("edge", {v(y), v(x)})}))}));
  b.axiom("isolated", {x}, neg(b.atom("reach", {v(x)})));
  b.init("start", {"n1"});
  b.init("edge", {"n1", "n2"});
  b.init("edge", {"n2", "n3"});
  b.goal(b.atom("isolated", {b.obj("n3")}));
  const GroundTask t = ground(b.build());
  EXPECT_EQ(operator_names(t), (Names{"(cut n1 n2)", "(cut n2 n3)"}));
  EXPECT_EQ(t.num_axiom_layers, 2);
  Names axioms;
  for (const auto& ax : t.axioms) {
    axioms.push_back(
        fmt::format("{} :- {} @{}", t.facts[ax.head].name, render(t, ax.body), ax.layer));
  }
  std::sort(axioms.begin(), axioms.end());
  EXPECT_EQ(axioms, (Names{"(isolated n3) :- (not (reach n3)) @1", "(reach n1) :-  @0",
                           "(reach n2) :- (edge n1 n2) (reach n1) @0",
                           "(reach n3) :- (edge n2 n3) (reach n2) @0"}));
  // Axioms are sorted by layer, derived facts flagged and never initially true.
  EXPECT_TRUE(std::is_sorted(t.axioms.begin(), t.axioms.end(),
                             [](const auto& a, const auto& c) { return a.layer < c.layer; }));
  for (FactId f : t.initial_state) EXPECT_FALSE(t.facts[f].is_derived);
}

TEST(Grounder, CycleThroughNegationIsRejected) {
  TaskBuilder b;
  b.objects("object", {"a"});
  b.predicate("p", {"object"}, true);
  b.predicate("q", {"object"}, true);
  auto x = b.var("?x", 0);
  b.axiom("p", {x}, neg(b.atom("q", {v(x)})));
  b.axiom("q", {x}, neg(b.atom("p", {v(x)})));
  b.goal(b.atom("p", {b.obj("a")}));
  try {
    ground(b.build());
    FAIL() << "expected SemanticError";
  } catch (const SemanticError& e) {
    EXPECT_NE(std::string(e.what()).find("not stratified"), std::string::npos) << e.what();
  }
}

TEST(Grounder, ActionCostsFromStaticFunctions) {
  GroundStatistics stats;
  const GroundTask t = ground(cost_task(3, 2.4).build(), &stats);
  EXPECT_TRUE(t.has_action_costs);
  EXPECT_EQ(find_operator(t, "(drive t1 a b)")->cost, 3);
  EXPECT_EQ(find_operator(t, "(drive t1 b c)")->cost, 2);  // rounded, with a warning
  ASSERT_EQ(stats.warnings.size(), 1u);
  EXPECT_NE(stats.warnings[0].message.find("non-integer"), std::string::npos);
  // An action without a cost effect costs 0 in a task with costs.
  EXPECT_EQ(find_operator(t, "(paint b)")->cost, 0);

  // Without a cost metric every operator costs 1.
  TaskBuilder unit = cost_task(3, 2);
  unit.raw().has_action_costs = false;
  const GroundTask u = ground(unit.build());
  EXPECT_FALSE(u.has_action_costs);
  for (const auto& op : u.operators) EXPECT_EQ(op.cost, 1);
}

TEST(Grounder, NegativeCostIsASemanticError) {
  EXPECT_THROW(ground(cost_task(3, -1).build()), SemanticError);
}

TEST(Grounder, CostOnAFluentFunctionIsUnsupported) {
  TaskBuilder b = cost_task(1, 1);
  NumericExpression e;
  e.kind = NumericExpression::Kind::kFunction;
  e.function = b.raw().find_function("total-cost");
  b.raw().actions[0].cost = e;
  EXPECT_THROW(ground(b.build()), UnsupportedFeature);
}

TEST(Grounder, NonConjunctiveGoalBecomesADerivedFact) {
  TaskBuilder b = road_task();
  b.goal(disj({b.atom("at", {b.obj("t1"), b.obj("b")}), b.atom("at", {b.obj("t1"), b.obj("c")})}));
  const GroundTask t = ground(b.build());
  ASSERT_EQ(t.goal.pos.size(), 1u);
  EXPECT_TRUE(t.goal.neg.empty());
  const Fact& g = t.facts[t.goal.pos[0]];
  EXPECT_EQ(g.name, "(new-goal)");
  EXPECT_TRUE(g.is_derived);
  Names bodies;
  for (const auto& ax : t.axioms) bodies.push_back(render(t, ax.body));
  std::sort(bodies.begin(), bodies.end());
  EXPECT_EQ(bodies, (Names{"(at t1 b)", "(at t1 c)"}));
  // Painting no longer matters.
  EXPECT_EQ(operator_names(t), (Names{"(drive t1 a b)", "(drive t1 b c)"}));
}

}  // namespace
}  // namespace fleetplan::planner
