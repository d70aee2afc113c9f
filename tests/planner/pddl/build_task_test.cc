// The LiftedTask the front end builds: types, objects, formulas, flattened effects, costs,
// axioms, initial state and metric, as lifted_task.h documents them.
#include <gtest/gtest.h>

#include "planner/pddl/front_end.h"
#include "tests/planner/pddl/pddl_test_util.h"

namespace fleetplan::planner::pddl {
namespace {

using test_util::build;
using test_util::domain_with;
using test_util::problem_with;

TEST(PddlLiftedTask, TypesRootAndImplicitParents) {
  const LiftedTask task = build(
      "(define (domain test) (:requirements :typing)\n"
      "  (:types truck - vehicle Place))",
      "(define (problem p) (:domain test) (:goal (and)))");
  ASSERT_EQ(task.types.size(), 4u);
  EXPECT_EQ(task.types[0].name, "object");
  EXPECT_EQ(task.types[0].parent, -1);
  const int truck = task.find_type("truck"), vehicle = task.find_type("vehicle");
  ASSERT_GE(truck, 0);
  ASSERT_GE(vehicle, 0);  // only used as a parent: declared implicitly
  EXPECT_EQ(task.types[truck].parent, vehicle);
  EXPECT_EQ(task.types[vehicle].parent, 0);
  EXPECT_EQ(task.types[task.find_type("place")].parent, 0);  // lower-cased
}

TEST(PddlLiftedTask, ConstantsComeBeforeObjects) {
  const LiftedTask task = build(domain_with(""), test_util::kSimpleProblem);
  ASSERT_EQ(task.objects.size(), 4u);
  EXPECT_EQ(task.objects[0].name, "depot");
  EXPECT_TRUE(task.objects[0].is_constant);
  EXPECT_EQ(task.objects[1].name, "t1");
  EXPECT_FALSE(task.objects[1].is_constant);
  EXPECT_EQ(task.objects[1].type, task.find_type("truck"));
  // objects_of_type covers subtypes.
  EXPECT_EQ(task.objects_of_type[task.find_type("vehicle")], std::vector<int>{1});
  EXPECT_EQ(task.objects_of_type[task.find_type("place")], (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(task.objects_of_type[0].size(), 4u);
}

TEST(PddlLiftedTask, UntypedDomainIsAllObject) {
  const LiftedTask task = build(
      "(define (domain test) (:predicates (p ?x)) (:action a :parameters (?x) :effect (p ?x)))",
      "(define (problem p) (:domain test) (:objects o1 o2) (:goal (p o1)))");
  ASSERT_EQ(task.types.size(), 1u);
  EXPECT_EQ(task.predicates[0].parameters[0].types, std::vector<int>{0});
  EXPECT_EQ(task.objects[1].type, 0);
}

TEST(PddlLiftedTask, EitherIsAUnionOfTypes) {
  const LiftedTask task = build(domain_with(
      "  (:action a :parameters (?x - (either truck place)) :precondition (free depot)\n"
      "   :effect (not (free depot)))"));
  const Variable& x = task.actions[0].parameters[0];
  EXPECT_EQ(x.name, "?x");
  EXPECT_EQ(x.slot, 0);
  EXPECT_EQ(x.types, (std::vector<int>{task.find_type("truck"), task.find_type("place")}));
  EXPECT_TRUE(task.fits(task.find_object("t1"), x.types));
}

TEST(PddlLiftedTask, EqualityIsNotAPredicate) {
  const LiftedTask task = build(domain_with(
      "  (:action a :parameters (?x ?y - place) :precondition (not (= ?x ?y)) :effect (free ?x))"));
  EXPECT_EQ(task.find_predicate("="), -1);
  const Formula& pre = task.actions[0].precondition;
  ASSERT_EQ(pre.kind, Formula::Kind::kNot);
  const Formula& eq = pre.children[0];
  ASSERT_EQ(eq.kind, Formula::Kind::kEquals);
  EXPECT_EQ(eq.terms, (std::vector<Term>{Term::variable(0), Term::variable(1)}));
}

TEST(PddlLiftedTask, FormulaConnectivesAndQuantifierSlots) {
  const LiftedTask task = build(domain_with(
      "  (:action a :parameters (?t - truck)\n"
      "   :precondition (and (or (free depot) (imply (at ?t depot) (free depot)))\n"
      "                      (exists (?p - place) (at ?t ?p)) (forall (?p - place) (free ?p)))\n"
      "   :effect (free depot))"));
  const Action& a = task.actions[0];
  ASSERT_EQ(a.precondition.kind, Formula::Kind::kAnd);
  ASSERT_EQ(a.precondition.children.size(), 3u);
  const Formula& disjunction = a.precondition.children[0];
  EXPECT_EQ(disjunction.kind, Formula::Kind::kOr);
  EXPECT_EQ(disjunction.children[1].kind, Formula::Kind::kImply);
  EXPECT_EQ(disjunction.children[0].atom.args, std::vector<Term>{Term::object(0)});
  const Formula& exists = a.precondition.children[1];
  ASSERT_EQ(exists.kind, Formula::Kind::kExists);
  ASSERT_EQ(exists.variables.size(), 1u);
  EXPECT_EQ(exists.variables[0].slot, 1);
  EXPECT_EQ(exists.variables[0].types, std::vector<int>{task.find_type("place")});
  EXPECT_EQ(exists.children[0].atom.args,
            (std::vector<Term>{Term::variable(0), Term::variable(1)}));
  // A sibling quantifier gets a fresh slot even though its variable has the same name.
  const Formula& forall = a.precondition.children[2];
  ASSERT_EQ(forall.kind, Formula::Kind::kForall);
  EXPECT_EQ(forall.variables[0].slot, 2);
  EXPECT_EQ(a.num_variables, 3);
  EXPECT_EQ(a.precondition.where.line, test_util::kDomainHeaderLines + 2);
  EXPECT_EQ(a.precondition.where.column, 18);
}

TEST(PddlLiftedTask, NoPreconditionIsTrue) {
  const LiftedTask task = build(domain_with("  (:action a :effect (free depot))"));
  EXPECT_EQ(task.actions[0].precondition.kind, Formula::Kind::kTrue);
  EXPECT_EQ(task.actions[0].num_variables, 0);
}

TEST(PddlLiftedTask, EffectsAreFlattened) {
  const LiftedTask task = build(domain_with(
      "  (:action a :parameters (?t - truck)\n"
      "   :effect (and (free depot)\n"
      "                (forall (?p - place) (when (at ?t ?p)\n"
      "                  (and (not (at ?t ?p)) (when (road ?p depot) (at ?t depot)))))))"));
  const Action& a = task.actions[0];
  ASSERT_EQ(a.effects.size(), 3u);
  EXPECT_TRUE(a.effects[0].variables.empty());
  EXPECT_EQ(a.effects[0].condition.kind, Formula::Kind::kTrue);
  EXPECT_FALSE(a.effects[0].negated);

  const Effect& del = a.effects[1];
  ASSERT_EQ(del.variables.size(), 1u);
  EXPECT_EQ(del.variables[0].slot, 1);
  EXPECT_TRUE(del.negated);
  EXPECT_EQ(del.condition.kind, Formula::Kind::kAtom);
  EXPECT_EQ(del.atom.predicate, task.find_predicate("at"));

  const Effect& nested = a.effects[2];
  EXPECT_FALSE(nested.negated);
  ASSERT_EQ(nested.condition.kind, Formula::Kind::kAnd);  // conjoined when conditions
  ASSERT_EQ(nested.condition.children.size(), 2u);
  EXPECT_EQ(nested.condition.children[1].atom.predicate, task.find_predicate("road"));
  EXPECT_EQ(nested.atom.args, (std::vector<Term>{Term::variable(0), Term::object(0)}));
  EXPECT_EQ(a.num_variables, 2);
}

TEST(PddlLiftedTask, ActionCostsAreSummed) {
  const LiftedTask task =
      build(domain_with("  (:action a :parameters (?x ?y - place)\n"
                        "   :effect (and (increase (total-cost) (distance ?x ?y)) (free ?x)\n"
                        "                (increase (total-cost) 2)))\n"
                        "  (:action b :effect (free depot))"),
            problem_with("  (:goal (free a)) (:metric minimize (total-cost))"));
  EXPECT_TRUE(task.has_action_costs);
  EXPECT_EQ(task.metric, Metric::kMinimizeTotalCost);
  const Action& a = task.actions[0];
  EXPECT_EQ(a.effects.size(), 1u);  // the cost is not an effect
  ASSERT_TRUE(a.cost);
  ASSERT_EQ(a.cost->kind, NumericExpression::Kind::kAdd);
  ASSERT_EQ(a.cost->children.size(), 2u);
  const NumericExpression& distance = a.cost->children[0];
  EXPECT_EQ(distance.kind, NumericExpression::Kind::kFunction);
  EXPECT_EQ(distance.function, task.find_function("distance"));
  EXPECT_EQ(distance.args, (std::vector<Term>{Term::variable(0), Term::variable(1)}));
  EXPECT_DOUBLE_EQ(a.cost->children[1].value, 2);
  EXPECT_FALSE(task.actions[1].cost);
}

TEST(PddlLiftedTask, NoMetricMeansUnitCost) {
  const LiftedTask task =
      build(domain_with("  (:action a :effect (and (free depot) (increase (total-cost) 5)))"));
  EXPECT_FALSE(task.has_action_costs);
  EXPECT_EQ(task.metric, Metric::kNone);
  EXPECT_TRUE(task.actions[0].cost);
}

TEST(PddlLiftedTask, InitAtomsAndValues) {
  const LiftedTask task = build(domain_with(""), test_util::kSimpleProblem);
  ASSERT_EQ(task.init.size(), 2u);
  EXPECT_EQ(to_string(task, task.init[0]), "(at t1 a)");
  ASSERT_EQ(task.init_values.size(), 2u);
  EXPECT_EQ(task.init_values[0].function, task.find_function("total-cost"));
  EXPECT_EQ(task.init_values[1].args, (std::vector<int>{2, 3}));
  EXPECT_DOUBLE_EQ(task.init_values[1].value, 3);
  EXPECT_EQ(task.goal.kind, Formula::Kind::kAtom);
}

TEST(PddlLiftedTask, DuplicateInitAtomsAreMerged) {
  const LiftedTask task =
      build(domain_with(""), problem_with("  (:init (free a) (FREE A)) (:goal (free a))"));
  EXPECT_EQ(task.init.size(), 3u);
}

TEST(PddlLiftedTask, DerivedPredicatesBecomeAxioms) {
  const LiftedTask task = build(
      domain_with("  (:derived (free ?p) (not (exists (?v - vehicle) (at ?v ?p))))\n"
                  "  (:action a :precondition (free depot) :effect (not (road depot depot)))"));
  const int free = task.find_predicate("free");
  EXPECT_TRUE(task.predicates[free].is_derived);
  EXPECT_FALSE(task.predicates[task.find_predicate("at")].is_derived);
  ASSERT_EQ(task.axioms.size(), 1u);
  const Axiom& axiom = task.axioms[0];
  EXPECT_EQ(axiom.predicate, free);
  ASSERT_EQ(axiom.parameters.size(), 1u);
  EXPECT_EQ(axiom.parameters[0].slot, 0);
  // An untyped head variable takes the type the predicate declares.
  EXPECT_EQ(axiom.parameters[0].types, std::vector<int>{task.find_type("place")});
  EXPECT_EQ(axiom.body.kind, Formula::Kind::kNot);
  EXPECT_EQ(axiom.num_variables, 2);
  EXPECT_EQ(axiom.where.line, test_util::kDomainHeaderLines + 1);
  EXPECT_EQ(axiom.where.column, 3);
}

TEST(PddlLiftedTask, NamesAreLowerCased) {
  const LiftedTask task = build(
      "(DEFINE (DOMAIN Test) (:PREDICATES (On ?X)) (:ACTION Put :PARAMETERS (?X) :EFFECT (On ?X)))",
      "(define (problem P) (:domain TEST) (:objects A) (:init (ON A)) (:goal (On a)))");
  EXPECT_EQ(task.domain_name, "test");
  EXPECT_EQ(task.problem_name, "p");
  EXPECT_EQ(task.predicates[0].name, "on");
  EXPECT_EQ(task.actions[0].name, "put");
  EXPECT_EQ(task.actions[0].parameters[0].name, "?x");
  EXPECT_EQ(task.objects[0].name, "a");
}

TEST(PddlLiftedTask, RequirementsOfBothFiles) {
  const LiftedTask task =
      build("(define (domain test) (:requirements :STRIPS :typing) (:predicates (p)))",
            "(define (problem p) (:domain test) (:requirements :typing :equality) (:goal (p)))");
  EXPECT_EQ(task.requirements, (std::vector<std::string>{":strips", ":typing", ":equality"}));
}

}  // namespace
}  // namespace fleetplan::planner::pddl
