// Grounding of hand-made tasks (typing, static pruning, (in)equality, negative preconditions,
// no-ops, scale), each with the expected operators and facts worked out by hand.
#include "planner/ground/grounder.h"

#include <gtest/gtest.h>

#include "tests/planner/ground/ground_test_util.h"
#include "tests/planner/ground/sample_tasks.h"
#include "tests/planner/task_builder.h"

namespace fleetplan::planner {
namespace {

using testing::blocks;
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

TEST(Grounder, TypesAndStaticPredicatesPrune) {
  GroundOptions keep_all;
  keep_all.remove_irrelevant = false;
  GroundStatistics stats;
  const GroundTask t = ground(road_task().build(), &stats, keep_all);
  // t2 is nowhere, roads are one-way: two drives; paint works on every location.
  EXPECT_EQ(operator_names(t),
            (Names{"(drive t1 a b)", "(drive t1 b c)", "(paint a)", "(paint b)", "(paint c)"}));
  // road is static: no fact; (at t2 ..) is never reachable.
  EXPECT_EQ(fact_names(t), (Names{"(at t1 a)", "(at t1 b)", "(at t1 c)", "(painted a)",
                                  "(painted b)", "(painted c)"}));
  const GroundOperator* op = find_operator(t, "(drive t1 a b)");
  ASSERT_NE(op, nullptr);
  EXPECT_EQ(render(t, op->precondition), "(at t1 a)");
  EXPECT_EQ(effects(t, *op), (Names{"+(at t1 b)", "-(at t1 a)"}));
  EXPECT_EQ(op->args.size(), 3u);
  EXPECT_EQ(op->action, 0);
  EXPECT_EQ(op->cost, 1);
  EXPECT_EQ(testing::initial_state(t), (Names{"(at t1 a)"}));
  EXPECT_EQ(render(t, t.goal), "(at t1 c) (painted b)");
  EXPECT_EQ(stats.reachable_actions, 5u);
}

TEST(Grounder, IrrelevantOperatorsAreRemoved) {
  GroundStatistics stats;
  const GroundTask t = ground(road_task().build(), &stats);
  EXPECT_EQ(operator_names(t), (Names{"(drive t1 a b)", "(drive t1 b c)", "(paint b)"}));
  EXPECT_EQ(stats.operators_dropped_irrelevant, 2u);
  // Facts nothing reads any more disappear with them.
  EXPECT_EQ(fact_names(t), (Names{"(at t1 a)", "(at t1 b)", "(at t1 c)", "(painted b)"}));
}

TEST(Grounder, ConditionsAreSortedAndUnique) {
  const GroundTask t = ground(road_task().build());
  for (const auto& op : t.operators) {
    EXPECT_TRUE(std::is_sorted(op.precondition.pos.begin(), op.precondition.pos.end()));
    EXPECT_TRUE(std::adjacent_find(op.precondition.pos.begin(), op.precondition.pos.end()) ==
                op.precondition.pos.end());
  }
  EXPECT_TRUE(std::is_sorted(t.initial_state.begin(), t.initial_state.end()));
}

TEST(Grounder, EqualityIsCheckedDuringTheJoin) {
  TaskBuilder b;
  b.objects("object", {"a", "b", "c"});
  b.predicate("here", {"object"});
  b.predicate("marked", {"object", "object"});
  auto x = b.var("?x", 0), y = b.var("?y", 1);
  b.action("go", {x, y}, conj({b.atom("here", {v(x)}), neg(equals(v(x), v(y)))}),
           {b.del("here", {v(x)}), b.add("here", {v(y)})});
  b.action("mark", {x, y}, conj({equals(v(x), v(y)), neg(equals(v(x), b.obj("c")))}),
           {b.add("marked", {v(x), v(y)})});
  b.init("here", {"a"});
  b.goal(conj({b.atom("here", {b.obj("c")}), b.atom("marked", {b.obj("a"), b.obj("a")}),
               b.atom("marked", {b.obj("b"), b.obj("b")})}));
  const GroundTask t = ground(b.build());
  EXPECT_EQ(operator_names(t), (Names{"(go a b)", "(go a c)", "(go b a)", "(go b c)", "(go c a)",
                                      "(go c b)", "(mark a a)", "(mark b b)"}));
}

TEST(Grounder, NegativePreconditions) {
  TaskBuilder b;
  b.objects("object", {"a", "b", "c"});
  b.predicate("occupied", {"object"});
  b.predicate("blocked", {"object"});
  b.predicate("broken", {"object"});
  auto x = b.var("?x", 0);
  b.action("enter", {x},
           conj({neg(b.atom("occupied", {v(x)})), neg(b.atom("blocked", {v(x)})),
                 neg(b.atom("broken", {v(x)}))}),
           {b.add("occupied", {v(x)})});
  b.action("repair", {x}, b.atom("broken", {v(x)}), {b.del("broken", {v(x)})});
  b.init("blocked", {"b"});
  b.init("broken", {"a"});
  b.goal(conj({b.atom("occupied", {b.obj("a")}), b.atom("occupied", {b.obj("c")})}));
  const GroundTask t = ground(b.build());
  // (enter b) fails the static negative test; (not (broken c)) always holds and disappears.
  EXPECT_EQ(operator_names(t), (Names{"(enter a)", "(enter c)", "(repair a)"}));
  EXPECT_EQ(render(t, find_operator(t, "(enter a)")->precondition),
            "(not (broken a)) (not (occupied a))");
  EXPECT_EQ(render(t, find_operator(t, "(enter c)")->precondition), "(not (occupied c))");
}

TEST(Grounder, ContradictoryPreconditionDropsTheOperator) {
  TaskBuilder b;
  b.objects("object", {"a", "b"});
  b.predicate("p", {"object"});
  b.predicate("done", {"object", "object"});
  auto x = b.var("?x", 0), y = b.var("?y", 1);
  b.action("act", {x, y}, conj({b.atom("p", {v(x)}), neg(b.atom("p", {v(y)}))}),
           {b.add("done", {v(x), v(y)}), b.del("p", {v(x)})});
  b.init("p", {"a"});
  b.init("p", {"b"});
  b.goal(
      conj({b.atom("done", {b.obj("a"), b.obj("b")}), b.atom("done", {b.obj("b"), b.obj("a")})}));
  GroundStatistics stats;
  const GroundTask t = ground(b.build(), &stats);
  EXPECT_EQ(operator_names(t), (Names{"(act a b)", "(act b a)"}));
  EXPECT_EQ(stats.operators_dropped_contradictory, 2u);
}

TEST(Grounder, NoopOperatorsAreDropped) {
  TaskBuilder b;
  b.type("room");
  b.objects("room", {"a", "b"});
  b.predicate("at-robby", {"room"});
  auto from = b.var("?from", 0, "room"), to = b.var("?to", 1, "room");
  b.action("move", {from, to}, b.atom("at-robby", {v(from)}),
           {b.add("at-robby", {v(to)}), b.del("at-robby", {v(from)})});
  b.init("at-robby", {"a"});
  b.goal(b.atom("at-robby", {b.obj("b")}));
  GroundStatistics stats;
  const GroundTask t = ground(b.build(), &stats);
  // (move a a) adds what it deletes: the add wins and nothing changes.
  EXPECT_EQ(operator_names(t), (Names{"(move a b)", "(move b a)"}));
  EXPECT_EQ(stats.operators_dropped_noop, 2u);

  GroundOptions keep;
  keep.keep_noop_effects = true;
  keep.remove_irrelevant = false;
  const GroundTask kept = ground(b.build(), nullptr, keep);
  ASSERT_NE(find_operator(kept, "(move a a)"), nullptr);
  // Add wins over delete even when no-op effects are kept.
  EXPECT_EQ(effects(kept, *find_operator(kept, "(move a a)")), (Names{"+(at-robby a)"}));
}

// A step takes the resource and frees it in one effect, the add wins: a resource that nothing
// else takes is available in every reachable state.
TEST(Grounder, FactsTrueInEveryStateAreRemoved) {
  TaskBuilder b;
  b.type("resource");
  b.type("sheet");
  b.objects("resource", {"r1", "r2"});
  b.objects("sheet", {"s"});
  b.predicate("available", {"resource"});
  b.predicate("breakable", {"resource"});
  b.predicate("jammed", {"resource"});
  b.predicate("at-entry", {"sheet"});
  b.predicate("at-exit", {"sheet"});
  auto r = b.var("?r", 0, "resource"), sheet = b.var("?s", 1, "sheet");
  b.action("use", {r, sheet},
           conj({b.atom("available", {v(r)}), b.atom("at-entry", {v(sheet)})}),
           {b.del("available", {v(r)}), b.add("available", {v(r)}),
            b.del("at-entry", {v(sheet)}), b.add("at-exit", {v(sheet)})});
  b.action("break", {r}, conj({b.atom("breakable", {v(r)}), b.atom("available", {v(r)})}),
           {b.del("available", {v(r)})});
  b.action("jam", {r}, neg(b.atom("available", {v(r)})), {b.add("jammed", {v(r)})});
  b.init("available", {"r1"});
  b.init("available", {"r2"});
  b.init("breakable", {"r2"});
  b.init("at-entry", {"s"});
  b.goal(conj({b.atom("at-exit", {b.obj("s")}), b.atom("jammed", {b.obj("r2")})}));
  GroundOptions all;
  all.remove_irrelevant = false;
  GroundStatistics stats;
  const GroundTask t = ground(b.build(), &stats, all);
  // (available r1) holds forever: it leaves (use r1 s)'s precondition, and (jam r1) can never
  // apply. (available r2) can be lost, so it stays.
  EXPECT_EQ(operator_names(t), (Names{"(break r2)", "(jam r2)", "(use r1 s)", "(use r2 s)"}));
  EXPECT_EQ(render(t, find_operator(t, "(use r1 s)")->precondition), "(at-entry s)");
  EXPECT_EQ(render(t, find_operator(t, "(use r2 s)")->precondition),
            "(at-entry s) (available r2)");
  EXPECT_EQ(fact_names(t),
            (Names{"(at-entry s)", "(at-exit s)", "(available r2)", "(jammed r2)"}));
  EXPECT_EQ(stats.facts_constant, 1u);
  EXPECT_EQ(stats.operators_dropped_constant, 1u);

  GroundOptions keep = all;
  keep.remove_constant_facts = false;
  const GroundTask kept = ground(b.build(), nullptr, keep);
  ASSERT_NE(find_operator(kept, "(jam r1)"), nullptr);
  EXPECT_EQ(render(kept, find_operator(kept, "(use r1 s)")->precondition),
            "(at-entry s) (available r1)");
}

// A mutex group needs exactly one fact true initially, counted before the constant facts go (as
// Fast Downward checks its groups on the initial state of the task before simplifying it): the
// truck is at a and at b at the start, a is never left, so {(at t b), (at t c)} is no group.
TEST(Grounder, MutexGroupsCountTheConstantFactsInTheInitialState) {
  TaskBuilder b;
  b.objects("object", {"t", "a", "b", "c"});
  b.predicate("at", {"object", "object"});
  b.predicate("road", {"object", "object"});
  auto truck = b.var("?t", 0), from = b.var("?from", 1), to = b.var("?to", 2);
  b.action("move", {truck, from, to},
           conj({b.atom("at", {v(truck), v(from)}), b.atom("road", {v(from), v(to)})}),
           {b.del("at", {v(truck), v(from)}), b.add("at", {v(truck), v(to)})});
  b.init("at", {"t", "a"});
  b.init("at", {"t", "b"});
  b.init("road", {"b", "c"});
  b.goal(b.atom("at", {b.obj("t"), b.obj("c")}));
  GroundStatistics stats;
  const GroundTask t = ground(b.build(), &stats);
  EXPECT_EQ(fact_names(t), (Names{"(at t b)", "(at t c)"}));
  EXPECT_EQ(stats.facts_constant, 1u);
  EXPECT_TRUE(t.mutex_groups.empty());
}

TEST(Grounder, UnreachableGoalGivesAnUnsolvableTask) {
  TaskBuilder b = road_task();
  b.goal(b.atom("at", {b.obj("t2"), b.obj("c")}));
  GroundStatistics stats;
  const GroundTask t = ground(b.build(), &stats);
  EXPECT_FALSE(stats.goal_relaxed_reachable);
  ASSERT_EQ(t.goal.pos.size(), 1u);
  EXPECT_EQ(t.facts[t.goal.pos[0]].name, "(at t2 c)");
  EXPECT_EQ(t.num_operators(), 0);
}

TEST(Grounder, ThousandsOfObjectsJoinThroughIndexes) {
  // A chain of 3000 locations: 9 million (from, to) pairs, 2999 roads. The join looks roads up
  // by their first argument, so only the 2999 instances are ever built.
  TaskBuilder b;
  b.type("location");
  std::vector<std::string> names;
  for (int i = 0; i < 3000; ++i) names.push_back(fmt::format("l{}", i));
  b.objects("location", names);
  b.predicate("at", {"location"});
  b.predicate("road", {"location", "location"});
  auto from = b.var("?from", 0, "location"), to = b.var("?to", 1, "location");
  b.action("go", {from, to}, conj({b.atom("at", {v(from)}), b.atom("road", {v(from), v(to)})}),
           {b.del("at", {v(from)}), b.add("at", {v(to)})});
  for (int i = 0; i + 1 < 3000; ++i) b.init("road", {names[i], names[i + 1]});
  b.init("at", {"l0"});
  b.goal(b.atom("at", {b.obj("l2999")}));
  GroundStatistics stats;
  const GroundTask t = ground(b.build(), &stats);
  EXPECT_EQ(t.num_operators(), 2999);
  EXPECT_EQ(t.num_facts(), 3000);
  EXPECT_EQ(stats.reachable_actions, 2999u);
}

TEST(Grounder, H2PruningRemovesOperatorsNeedingMutexFacts) {
  // One block: (stack b b) needs (holding b) and (clear b), never true together; with it gone,
  // (on b b) is never reached and (unstack b b) can never apply either.
  TaskBuilder b = blocks({"b1"});
  b.goal(conj({b.atom("on", {b.obj("b1"), b.obj("b1")}), b.atom("ontable", {b.obj("b1")})}));
  GroundOptions plain_options;
  plain_options.mutex_pruning = false;
  const GroundTask plain = ground(b.build(), nullptr, plain_options);
  EXPECT_EQ(operator_names(plain),
            (Names{"(pick-up b1)", "(put-down b1)", "(stack b1 b1)", "(unstack b1 b1)"}));
  GroundOptions h2 = plain_options;
  h2.h2_pruning = true;
  GroundStatistics stats;
  const GroundTask pruned = ground(b.build(), &stats, h2);
  EXPECT_EQ(operator_names(pruned), (Names{"(pick-up b1)", "(put-down b1)"}));
  EXPECT_EQ(stats.operators_dropped_h2, 2u);
  // The mutex invariant {(holding ?x) (clear ?x) (on * ?x)} (the default) finds the same two:
  // (stack b1 b1) needs (holding b1), (clear b1); (unstack b1 b1) needs (on b1 b1), (clear b1).
  GroundStatistics mutex_stats;
  EXPECT_EQ(operator_names(ground(b.build(), &mutex_stats)),
            (Names{"(pick-up b1)", "(put-down b1)"}));
  EXPECT_EQ(mutex_stats.operators_dropped_mutex, 2u);
}

}  // namespace
}  // namespace fleetplan::planner
