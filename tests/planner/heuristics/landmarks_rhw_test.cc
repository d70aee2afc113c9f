// RHW landmarks (disjunctive ones, "not f" ones, lookahead) and landmark count over them, on
// hand-made tasks worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>

#include "planner/heuristics/landmark_count.h"
#include "planner/heuristics/landmark_graph.h"
#include "planner/heuristics/relaxation_heuristic.h"
#include "tests/planner/heuristics/test_tasks.h"

namespace fleetplan::planner {
namespace {

std::vector<StateWord> pack(const GroundTask& task, const std::vector<FactId>& facts) {
  std::vector<StateWord> w(std::max(1, words_for_facts(task.num_facts())), 0);
  for (FactId f : facts) set_bit(w, f);
  return w;
}

LandmarkGraphOptions rhw() {
  LandmarkGraphOptions options;
  options.factory = LandmarkFactory::kRhw;
  return options;
}

std::vector<OperatorId> unique_sorted(std::vector<OperatorId> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// A robot at s can work in room a or in room b (both facts of predicate "at"):
//   go-a: at-s -> at-a, not at-s     go-b: at-s -> at-b, not at-s
//   work-a: at-a -> done             work-b: at-b -> done           init {at-s}, goal {done}.
// Back-chaining from done: its first achievers work-a, work-b share no precondition, but each
// needs an "at" fact: {at-a, at-b} is a disjunctive landmark, greedy-necessary before done.
// The disjunction's first achievers go-a, go-b (reachable without at-a and at-b) share at-s,
// a landmark true initially, greedy-necessary before the disjunction. Nothing else: 3
// landmarks. The h^1 factory finds only done and at-s.
GroundTask two_rooms() {
  testing::TaskBuilder b;
  const FactId at_s = b.fact("at s"), at_a = b.fact("at a"), at_b = b.fact("at b"),
               done = b.fact("done");
  b.op("go-a", {at_s}, {at_a}, {at_s});
  b.op("go-b", {at_s}, {at_b}, {at_s});
  b.op("work-a", {at_a}, {done});
  b.op("work-b", {at_b}, {done});
  b.init({at_s});
  b.goal({done});
  GroundTask task = b.build();
  for (FactId f : {at_s, at_a, at_b}) task.facts[f].predicate = 0;
  task.facts[done].predicate = 1;
  return task;
}

TEST(RhwLandmarks, DisjunctiveLandmarkFromAchieversOfOnePredicate) {
  const GroundTask task = two_rooms();
  const FactId at_s = 0, at_a = 1, at_b = 2, done = 3;
  EXPECT_EQ(LandmarkGraph(task).size(), 2);  // h^1: done, at-s
  const LandmarkGraph graph(task, rhw());
  ASSERT_EQ(graph.size(), 3);
  const int d = graph.find(at_a);
  ASSERT_GE(d, 0);
  EXPECT_EQ(graph.find(at_b), d);
  const Landmark& disj = graph.landmarks()[d];
  EXPECT_TRUE(disj.disjunctive);
  EXPECT_EQ(disj.facts, (std::vector<FactId>{at_a, at_b}));
  EXPECT_EQ(disj.first_achievers, (std::vector<OperatorId>{0, 1}));
  EXPECT_EQ(disj.greedy_necessary_parents, (std::vector<int>{graph.find(at_s)}));
  const Landmark& goal = graph.landmarks()[graph.find(done)];
  EXPECT_TRUE(goal.is_goal);
  EXPECT_FALSE(goal.disjunctive);
  EXPECT_EQ(goal.first_achievers, (std::vector<OperatorId>{2, 3}));
  EXPECT_EQ(goal.greedy_necessary_parents, (std::vector<int>{d}));
  EXPECT_TRUE(graph.landmarks()[graph.find(at_s)].true_in_initial_state);
}

// Landmark count over it: initially done and the disjunction (h = 2); after go-a the
// disjunction holds (h = 1), and at-s, lost, is not needed again (its only child is reached).
// Preferred operators initially: the applicable achievers of the disjunction, go-a and go-b.
TEST(RhwLandmarks, CountReachesADisjunctionWhenAnyFactHolds) {
  const GroundTask task = two_rooms();
  LandmarkCountHeuristic h(task, rhw(), /*preferred_operators=*/true);
  const auto s0 = pack(task, {0}), s1 = pack(task, {1}), s2 = pack(task, {1, 3});
  h.notify_initial_state(StateView(s0), 0);
  std::vector<OperatorId> preferred;
  EXPECT_EQ(h.compute(StateView(s0), 0, &preferred), 2);
  EXPECT_EQ(unique_sorted(preferred), (std::vector<OperatorId>{0, 1}));
  h.notify_transition(0, 0, StateView(s1), 1);
  preferred.clear();
  EXPECT_EQ(h.compute(StateView(s1), 1, &preferred), 1);
  EXPECT_EQ(unique_sorted(preferred), (std::vector<OperatorId>{2}));  // work-a
  h.notify_transition(1, 2, StateView(s2), 2);
  EXPECT_EQ(h.compute(StateView(s2), 2, nullptr), 0);
}

// "f is false" landmarks: act needs (not blocked), which only unblock achieves. RHW finds
// not-blocked (encoded ~blocked), greedy-necessary before done; h = 2, then 1 after unblock.
TEST(RhwLandmarks, NegativePreconditionIsALandmark) {
  testing::TaskBuilder b;
  const FactId blocked = b.fact("blocked"), done = b.fact("done");
  b.op("unblock", {blocked}, {}, {blocked});
  b.op("act", {}, {done}, {}, 1, {blocked});
  b.init({blocked});
  b.goal({done});
  const GroundTask task = b.build();
  const LandmarkGraph graph(task, rhw());
  ASSERT_EQ(graph.size(), 3);  // done, not-blocked, and blocked (unblock's precondition)
  const auto& lms = graph.landmarks();
  const auto it = std::find_if(lms.begin(), lms.end(), [&](const Landmark& lm) {
    return lm.facts == std::vector{~blocked};
  });
  ASSERT_NE(it, lms.end());
  EXPECT_EQ(it->achievers, (std::vector<OperatorId>{0}));
  EXPECT_EQ(lms[graph.find(done)].greedy_necessary_parents,
            (std::vector<int>{static_cast<int>(it - lms.begin())}));
  LandmarkCountHeuristic h(task, rhw(), false);
  const auto s0 = pack(task, {blocked}), s1 = pack(task, {});
  h.notify_initial_state(StateView(s0), 0);
  EXPECT_EQ(h.compute(StateView(s0), 0, nullptr), 2);
  h.notify_transition(0, 0, StateView(s1), 1);
  EXPECT_EQ(h.compute(StateView(s1), 1, nullptr), 1);
}

// A dead end the "not f" landmarks see: act needs (not blocked), nothing ever deletes blocked,
// and block adds it. After block, not-blocked (reached initially, lost) is needed again for
// done and has no achiever: a dead end. h^FF sees it too ("not blocked" is a proposition of the
// relaxation that no operator adds); the h^1 factory, without negative landmarks, does not.
TEST(RhwLandmarks, DeadEndWhenANeededLandmarkHasNoAchiever) {
  testing::TaskBuilder b;
  const FactId blocked = b.fact("blocked"), done = b.fact("done");
  b.op("block", {}, {blocked});
  b.op("act", {}, {done}, {}, 1, {blocked});
  b.init({});
  b.goal({done});
  const GroundTask task = b.build();
  LandmarkCountHeuristic h(task, rhw(), false);
  const auto s0 = pack(task, {}), s1 = pack(task, {blocked});
  h.notify_initial_state(StateView(s0), 0);
  EXPECT_EQ(h.compute(StateView(s0), 0, nullptr), 1);  // done
  h.notify_transition(0, 0, StateView(s1), 1);
  EXPECT_EQ(h.compute(StateView(s1), 1, nullptr), kDeadEnd);
  FFHeuristic ff(task, CostType::kOne);
  EXPECT_EQ(ff.compute(StateView(s1), 1, nullptr), kDeadEnd);
  EXPECT_EQ(ff.compute(StateView(s0), 0, nullptr), 1);
  // The h^1 factory has no "not blocked" landmark: it sees no dead end.
  LandmarkCountHeuristic h1(task, CostType::kOne);
  h1.notify_initial_state(StateView(s0), 0);
  h1.notify_transition(0, 0, StateView(s1), 1);
  EXPECT_EQ(h1.compute(StateView(s1), 1, nullptr), 1);
}

// A landmark unreachable in the relaxation over literals proves the task unsolvable: act
// needs (not blocked), blocked holds initially and nothing deletes it.
TEST(RhwLandmarks, UnreachableLandmarkIsADeadEndEverywhere) {
  testing::TaskBuilder b;
  const FactId blocked = b.fact("blocked"), done = b.fact("done");
  b.op("act", {}, {done}, {}, 1, {blocked});
  b.init({blocked});
  b.goal({done});
  const GroundTask task = b.build();
  LandmarkCountHeuristic h(task, rhw(), false);
  const auto s0 = pack(task, {blocked});
  h.notify_initial_state(StateView(s0), 0);
  EXPECT_EQ(h.compute(StateView(s0), 0, nullptr), kDeadEnd);
}

// Lookahead with a mutex group as the variable: a corridor a - c - b, the robot at a, goal
// at-b. Back-chaining gives at-c (go-c-b's precondition) anyway; with a second way c2 to b,
// shared preconditions give nothing, but the group's transition graph shows that every path
// a -> b passes through hub h: at-h is a landmark, naturally ordered before at-b.
//   a -> h, h -> c1, h -> c2, c1 -> b, c2 -> b.
TEST(RhwLandmarks, LookaheadFindsTheValueEveryPathPassesThrough) {
  testing::TaskBuilder b;
  const FactId a = b.fact("at a"), hub = b.fact("at h"), c1 = b.fact("at c1"), c2 = b.fact("at c2"),
               goal = b.fact("at b");
  b.op("a-h", {a}, {hub}, {a});
  b.op("h-c1", {hub}, {c1}, {hub});
  b.op("h-c2", {hub}, {c2}, {hub});
  b.op("c1-b", {c1}, {goal}, {c1});
  b.op("c2-b", {c2}, {goal}, {c2});
  b.init({a});
  b.goal({goal});
  GroundTask task = b.build();
  task.mutex_groups = {{a, hub, c1, c2, goal}};
  LandmarkGraphOptions options = rhw();
  options.rhw.disjunctive = false;  // {at c1, at c2} would be one (and find at-h from there)
  const LandmarkGraph graph(task, options);
  const int h = graph.find(hub);
  ASSERT_GE(h, 0);
  EXPECT_EQ(graph.landmarks()[graph.find(goal)].natural_parents, (std::vector<int>{h}));
  EXPECT_EQ(graph.find(c1), -1);
  EXPECT_EQ(graph.find(c2), -1);
  options.rhw.lookahead = false;
  EXPECT_EQ(LandmarkGraph(task, options).find(hub), -1);
}

}  // namespace
}  // namespace fleetplan::planner
