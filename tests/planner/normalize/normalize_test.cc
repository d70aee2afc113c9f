// Normalisation of hand-made formulas: negation normal form, quantifiers, disjunctions, goals,
// strata.
#include "planner/normalize/normalize.h"

#include <gtest/gtest.h>

#include "planner/normalize/condition_compiler.h"
#include "tests/planner/task_builder.h"

namespace fleetplan::planner {
namespace {

using testing::conj;
using testing::disj;
using testing::equals;
using testing::exists;
using testing::forall;
using testing::imply;
using testing::neg;
using testing::TaskBuilder;
using testing::v;

TaskBuilder base() {
  TaskBuilder b;
  b.objects("object", {"a", "b"});
  b.predicate("p", {"object"});
  b.predicate("q", {"object"});
  b.predicate("r", {});
  return b;
}

std::string pre(const LiftedTask& lifted, const NormalizedTask& t, std::size_t action) {
  std::string s;
  for (const auto& l : t.actions.at(action).precondition) {
    const std::string text = to_string(lifted, t, l, t.actions[action].parameters);
    s += s.empty() ? text : fmt::format(" {}", text);
  }
  return s;
}

TEST(Normalize, NegationIsPushedToTheAtoms) {
  TaskBuilder b = base();
  auto x = b.var("?x", 0);
  // not (p(x) or not q(x))  ==  not p(x) and q(x)
  b.action("act", {x}, neg(disj({b.atom("p", {v(x)}), neg(b.atom("q", {v(x)}))})),
           {b.add("r", {})});
  const LiftedTask lifted = b.build();
  const NormalizedTask t = normalize(lifted);
  ASSERT_EQ(t.actions.size(), 1u);
  EXPECT_EQ(pre(lifted, t, 0), "(not (p ?x)) (q ?x)");
}

TEST(Normalize, ImplicationSplitsIntoTwoVariants) {
  TaskBuilder b = base();
  auto x = b.var("?x", 0);
  b.action("act", {x}, imply(b.atom("p", {v(x)}), b.atom("q", {v(x)})), {b.add("r", {})});
  const LiftedTask lifted = b.build();
  const NormalizedTask t = normalize(lifted);
  ASSERT_EQ(t.actions.size(), 2u);
  EXPECT_EQ(pre(lifted, t, 0), "(not (p ?x))");
  EXPECT_EQ(pre(lifted, t, 1), "(q ?x)");
  EXPECT_EQ(t.actions[0].schema, 0);
  EXPECT_EQ(t.actions[1].schema, 0);
}

TEST(Normalize, ExistentialVariablesBecomeParameters) {
  TaskBuilder b = base();
  auto x = b.var("?x", 0), y = b.var("?y", 1);
  b.action("act", {x}, exists({y}, conj({b.atom("p", {v(x)}), b.atom("q", {v(y)})})),
           {b.add("r", {})});
  const LiftedTask lifted = b.build();
  const NormalizedTask t = normalize(lifted);
  ASSERT_EQ(t.actions.size(), 1u);
  ASSERT_EQ(t.actions[0].parameters.size(), 2u);
  EXPECT_EQ(t.actions[0].num_schema_parameters, 1);
  EXPECT_EQ(t.actions[0].parameters[1].name, "?y");
}

TEST(Normalize, UniversalBecomesNegatedDerivedPredicate) {
  TaskBuilder b = base();
  auto x = b.var("?x", 0), y = b.var("?y", 1);
  b.action("act", {x}, forall({y}, imply(b.atom("p", {v(y)}), b.atom("q", {v(x)}))),
           {b.add("r", {})});
  const LiftedTask lifted = b.build();
  const NormalizedTask t = normalize(lifted);
  ASSERT_EQ(t.actions.size(), 1u);
  ASSERT_EQ(t.actions[0].precondition.size(), 1u);
  const Literal& l = t.actions[0].precondition[0];
  EXPECT_TRUE(l.negated);
  const NormalPredicate& aux = t.predicates.at(l.predicate);
  EXPECT_TRUE(aux.is_derived);
  EXPECT_EQ(aux.arity, 1);  // the free variable ?x
  // aux(?x) :- exists ?y: p(?y) and not q(?x)
  ASSERT_EQ(t.axioms.size(), 1u);
  std::string body;
  for (const auto& lit : t.axioms[0].body) {
    const std::string text = to_string(lifted, t, lit, t.axioms[0].variables);
    body += body.empty() ? text : fmt::format(" {}", text);
  }
  EXPECT_EQ(body, "(p ?y) (not (q ?x))");
  EXPECT_EQ(t.axioms[0].variables.size(), 2u);
}

TEST(Normalize, TrivialEqualitiesAreDecided) {
  TaskBuilder b = base();
  auto x = b.var("?x", 0);
  b.action("never", {x}, equals(b.obj("a"), b.obj("b")), {b.add("r", {})});
  b.action("always", {x}, conj({equals(v(x), v(x)), b.atom("p", {v(x)})}), {b.add("r", {})});
  const LiftedTask lifted = b.build();
  const NormalizedTask t = normalize(lifted);
  ASSERT_EQ(t.actions.size(), 1u);
  EXPECT_EQ(t.actions[0].name, "always");
  EXPECT_EQ(pre(lifted, t, 0), "(p ?x)");
}

TEST(Normalize, ContradictoryClausesVanish) {
  TaskBuilder b = base();
  auto x = b.var("?x", 0);
  b.action("act", {x},
           conj({b.atom("p", {v(x)}), disj({neg(b.atom("p", {v(x)})), b.atom("q", {v(x)})})}),
           {b.add("r", {})});
  const LiftedTask lifted = b.build();
  const NormalizedTask t = normalize(lifted);
  ASSERT_EQ(t.actions.size(), 1u);
  EXPECT_EQ(pre(lifted, t, 0), "(p ?x) (q ?x)");
}

TEST(Normalize, WideDisjunctionsBecomeDerivedPredicates) {
  TaskBuilder b = base();
  auto x = b.var("?x", 0);
  std::vector<Formula> parts;
  for (int i = 0; i < 12; ++i) {
    parts.push_back(disj({b.atom("p", {v(x)}), b.atom("q", {b.obj(i % 2 ? "a" : "b")})}));
  }
  b.action("act", {x}, conj(parts), {b.add("r", {})});
  const LiftedTask lifted = b.build();
  NormalizeOptions options;
  options.max_clauses = 64;
  const NormalizedTask t = normalize(lifted, options);
  // 2^12 clauses would exceed the limit: some disjunctions became derived predicates.
  EXPECT_LE(t.actions.size(), 64u);
  EXPECT_FALSE(t.axioms.empty());
}

TEST(Normalize, ConditionalEffectDisjunctionSplitsTheEffect) {
  TaskBuilder b = base();
  auto x = b.var("?x", 0);
  b.action("act", {x}, conj({}),
           {b.add("r", {}, disj({b.atom("p", {v(x)}), b.atom("q", {v(x)})}))});
  const LiftedTask lifted = b.build();
  const NormalizedTask t = normalize(lifted);
  ASSERT_EQ(t.actions.size(), 1u);
  EXPECT_EQ(t.actions[0].effects.size(), 2u);
}

TEST(Normalize, ComplicatedGoalBecomesNewGoal) {
  TaskBuilder b = base();
  auto y = b.var("?y", 0);
  b.goal(exists({y}, b.atom("p", {v(y)})));
  const LiftedTask lifted = b.build();
  const NormalizedTask t = normalize(lifted);
  ASSERT_EQ(t.goal.size(), 1u);
  EXPECT_EQ(t.predicates.at(t.goal[0].predicate).name, "new-goal");
  ASSERT_EQ(t.axioms.size(), 1u);
  EXPECT_EQ(t.axioms[0].variables.size(), 1u);

  TaskBuilder plain = base();
  plain.goal(conj({plain.atom("p", {plain.obj("a")}), neg(plain.atom("q", {plain.obj("b")}))}));
  const LiftedTask plain_lifted = plain.build();
  const NormalizedTask pt = normalize(plain_lifted);
  EXPECT_EQ(pt.goal.size(), 2u);
  EXPECT_TRUE(pt.axioms.empty());
}

TEST(Normalize, StaticPredicatesAreMarked) {
  TaskBuilder b = base();
  auto x = b.var("?x", 0);
  b.action("act", {x}, b.atom("p", {v(x)}), {b.del("q", {v(x)})});
  const NormalizedTask t = normalize(b.build());
  EXPECT_TRUE(t.predicates[0].is_static);   // p
  EXPECT_FALSE(t.predicates[1].is_static);  // q: deleted
  EXPECT_TRUE(t.predicates[2].is_static);   // r: nothing changes it
}

TEST(Normalize, StrataFollowNegation) {
  TaskBuilder b = base();
  b.predicate("d1", {"object"}, true);
  b.predicate("d2", {"object"}, true);
  b.predicate("d3", {"object"}, true);
  auto x = b.var("?x", 0);
  b.axiom("d1", {x}, b.atom("p", {v(x)}));
  b.axiom("d2", {x}, conj({b.atom("d1", {v(x)}), neg(b.atom("q", {v(x)}))}));  // positive on d1
  b.axiom("d3", {x}, neg(b.atom("d2", {v(x)})));                               // negative on d2
  const NormalizedTask t = normalize(b.build());
  EXPECT_EQ(t.predicates[3].layer, 0);
  EXPECT_EQ(t.predicates[4].layer, 0);
  EXPECT_EQ(t.predicates[5].layer, 1);
  EXPECT_EQ(t.num_axiom_layers, 2);
  EXPECT_EQ(t.predicates[0].layer, -1);
}

TEST(Normalize, EffectOnDerivedPredicateIsRejected) {
  TaskBuilder b = base();
  b.predicate("d", {}, true);
  b.action("act", {}, conj({}), {b.add("d", {})});
  EXPECT_THROW(normalize(b.build()), SemanticError);
}

}  // namespace
}  // namespace fleetplan::planner
