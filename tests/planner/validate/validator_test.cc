// The validator's failure kinds and messages, on hand-built tasks.
#include "planner/validate/validator.h"

#include <gtest/gtest.h>

#include "tests/planner/task_builder.h"

namespace fleetplan::planner {
namespace {

using namespace fleetplan::planner::testing;
using Kind = ValidationFailure::Kind;

// Blocks world with three blocks: b on a, a and c on the table.
LiftedTask blocks() {
  TaskBuilder t;
  const int a = t.object("a"), b = t.object("b"), c = t.object("c");
  const int on = t.predicate("on", {0, 0}), ontable = t.predicate("ontable", {0}),
            clear = t.predicate("clear", {0}), handempty = t.predicate("handempty"),
            holding = t.predicate("holding", {0});
  t.action("pick-up", {var("?x", 0)},
           conj({atom(clear, {V(0)}), atom(ontable, {V(0)}), atom(handempty, {})}),
           {del(ontable, {V(0)}), del(clear, {V(0)}), del(handempty, {}), add(holding, {V(0)})});
  t.action("put-down", {var("?x", 0)}, atom(holding, {V(0)}),
           {del(holding, {V(0)}), add(clear, {V(0)}), add(handempty, {}), add(ontable, {V(0)})});
  t.action("stack", {var("?x", 0), var("?y", 1)},
           conj({atom(holding, {V(0)}), atom(clear, {V(1)})}),
           {del(holding, {V(0)}), del(clear, {V(1)}), add(clear, {V(0)}), add(handempty, {}),
            add(on, {V(0), V(1)})});
  t.action("unstack", {var("?x", 0), var("?y", 1)},
           conj({atom(on, {V(0), V(1)}), atom(clear, {V(0)}), atom(handempty, {})}),
           {add(holding, {V(0)}), add(clear, {V(1)}), del(clear, {V(0)}), del(handempty, {}),
            del(on, {V(0), V(1)})});
  t.init(clear, {b});
  t.init(clear, {c});
  t.init(ontable, {a});
  t.init(ontable, {c});
  t.init(on, {b, a});
  t.init(handempty, {});
  t.goal(conj({atom(on, {Term::object(a), Term::object(b)}),
               atom(on, {Term::object(b), Term::object(c)})}));
  return t.build();
}

const char* kSolution = "(unstack b a)\n(stack b c)\n(pick-up a)\n(stack a b)\n";

ValidationReport run(const LiftedTask& task, std::string_view plan_text) {
  return validate_plan(task, read_plan(plan_text, "t.plan"));
}

TEST(Validator, AcceptsAValidPlan) {
  const LiftedTask task = blocks();
  const ValidationReport r = run(task, kSolution);
  EXPECT_TRUE(r.valid);
  EXPECT_FALSE(r.failure.has_value());
  EXPECT_EQ(r.steps, 4);
  EXPECT_DOUBLE_EQ(r.cost, 4);
  EXPECT_EQ(r.format(task), "VALID: 4 steps, cost 4");
}

TEST(Validator, ListsEveryUnsatisfiedPreconditionLiteral) {
  const LiftedTask task = blocks();
  const ValidationReport r = run(task, "(unstack b a)\n(pick-up B)\n");
  ASSERT_FALSE(r.valid);
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->kind, Kind::kUnsatisfiedPrecondition);
  EXPECT_EQ(r.failure->step, 1);
  EXPECT_EQ(r.failure->details,
            (std::vector<std::string>{"(clear b)", "(ontable b)", "(handempty)"}));
  EXPECT_EQ(r.failure->where.line, 2);
  EXPECT_EQ(r.steps, 1);
  EXPECT_EQ(r.format(task),
            "INVALID: step 2 (pick-up b): unsatisfied precondition (clear b), (ontable b), "
            "(handempty)\n  at t.plan:2");
}

TEST(Validator, ReportsUnmetGoal) {
  const LiftedTask task = blocks();
  const ValidationReport r = run(task, "(unstack b a)\n(stack b c)\n");
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->kind, Kind::kUnmetGoal);
  EXPECT_EQ(r.failure->step, -1);
  EXPECT_EQ(r.failure->details, (std::vector<std::string>{"(on a b)"}));
  EXPECT_EQ(r.steps, 2);
  EXPECT_EQ(r.format(task), "INVALID: goal not reached after 2 steps: (on a b)\n  in t.plan");
}

TEST(Validator, ReportsUnknownActionArityAndObject) {
  const LiftedTask task = blocks();
  ValidationReport r = run(task, "(unstack b a)\n(fly b)\n");
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->kind, Kind::kUnknownAction);
  EXPECT_EQ(r.failure->step, 1);
  EXPECT_EQ(r.failure->details, (std::vector<std::string>{"fly"}));
  EXPECT_EQ(r.format(task), "INVALID: step 2 (fly b): unknown action fly\n  at t.plan:2");

  r = run(task, "(unstack b)\n");
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->kind, Kind::kWrongArity);
  EXPECT_EQ(r.failure->step, 0);
  EXPECT_EQ(r.failure->details, (std::vector<std::string>{"2", "1"}));

  r = run(task, "(unstack b zz)\n");
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->kind, Kind::kUnknownObject);
  EXPECT_EQ(r.failure->details, (std::vector<std::string>{"zz"}));
  EXPECT_EQ(r.format(task), "INVALID: step 1 (unstack b zz): unknown object zz\n  at t.plan:1");
}

// Trucks drive between locations; packages are neither.
LiftedTask trucks() {
  TaskBuilder t;
  const int truck = t.type("truck"), location = t.type("location");
  const int either_t = t.type("vehicle");
  t.raw().types[truck].parent = either_t;
  const int t1 = t.object("t1", truck), l1 = t.object("l1", location);
  t.object("l2", location);
  t.object("p1", 0);
  const int at = t.predicate("at", {truck, location});
  t.action("drive", {var("?t", 0, {truck}), var("?from", 1, {location}), var("?to", 2, {location})},
           conj({atom(at, {V(0), V(1)}), neg(equals(V(1), V(2)))}),
           {del(at, {V(0), V(1)}), add(at, {V(0), V(2)})});
  t.action("honk", {var("?v", 0, {location, either_t})}, {}, {});
  t.init(at, {t1, l1});
  t.goal({});
  return t.build();
}

TEST(Validator, ChecksParameterTypes) {
  const LiftedTask task = trucks();
  ValidationReport r = run(task, "(drive t1 l1 l2)\n(drive t1 l2 p1)\n");
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->kind, Kind::kWrongType);
  EXPECT_EQ(r.failure->step, 1);
  EXPECT_EQ(r.failure->details, (std::vector<std::string>{"3", "p1", "object", "location"}));
  EXPECT_EQ(r.format(task),
            "INVALID: step 2 (drive t1 l2 p1): argument 3 (p1) is of type object, expected "
            "location\n  at t.plan:2");
  // A subtype fits, and so does any member of an `either`.
  EXPECT_TRUE(run(task, "(honk t1)\n(honk l1)\n").valid);
  r = run(task, "(honk p1)\n");
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->details.at(3), "(either location vehicle)");
}

TEST(Validator, EqualityInPreconditions) {
  const LiftedTask task = trucks();
  const ValidationReport r = run(task, "(drive t1 l1 l1)\n");
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->kind, Kind::kUnsatisfiedPrecondition);
  EXPECT_EQ(r.failure->details, (std::vector<std::string>{"(not (= l1 l1))"}));
}

TEST(Validator, ChecksTheStatedCost) {
  const LiftedTask task = blocks();
  std::string text = std::string(kSolution) + "; cost = 5 (unit cost)\n";
  ValidationReport r = run(task, text);
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->kind, Kind::kCostMismatch);
  EXPECT_EQ(r.failure->details, (std::vector<std::string>{"5", "4"}));
  EXPECT_EQ(r.failure->where.line, 5);
  EXPECT_EQ(r.format(task), "INVALID: the plan states cost 5 but its cost is 4\n  at t.plan:5");
  ValidateOptions lenient;
  lenient.check_stated_cost = false;
  EXPECT_TRUE(validate_plan(task, read_plan(text, "t.plan"), lenient).valid);
  EXPECT_TRUE(run(task, std::string(kSolution) + "; cost = 4 (unit cost)\n").valid);
}

TEST(Validator, OptionsCanSkipTheGoal) {
  const LiftedTask task = blocks();
  ValidateOptions prefix_only;
  prefix_only.check_goal = false;
  EXPECT_TRUE(validate_plan(task, read_plan("(unstack b a)\n", "t.plan"), prefix_only).valid);
}

TEST(Validator, EmptyPlanChecksTheInitialState) {
  const LiftedTask task = blocks();
  const ValidationReport r = run(task, "");
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_EQ(r.failure->kind, Kind::kUnmetGoal);
  EXPECT_EQ(r.failure->details.size(), 2u);
}

}  // namespace
}  // namespace fleetplan::planner
