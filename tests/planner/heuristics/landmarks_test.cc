// Landmarks and the landmark-count heuristic on hand-made tasks.
#include <gtest/gtest.h>

#include <algorithm>

#include "planner/heuristics/landmark_count.h"
#include "planner/heuristics/landmark_graph.h"
#include "tests/planner/heuristics/test_tasks.h"

namespace fleetplan::planner {
namespace {

std::vector<StateWord> pack(const GroundTask& task, const std::vector<FactId>& facts) {
  std::vector<StateWord> w(std::max(1, words_for_facts(task.num_facts())), 0);
  for (FactId f : facts) set_bit(w, f);
  return w;
}

// Diamond: every fact is a landmark (each goal has one achiever); labels give
// a < g1, a < g2, b < g2, s < everything.
TEST(LandmarkGraph, DiamondLandmarksAndOrderings) {
  const GroundTask task = testing::diamond_task();
  const LandmarkGraph graph(task);
  ASSERT_EQ(graph.size(), 5);
  for (FactId f = 0; f < 5; ++f) EXPECT_GE(graph.find(f), 0) << task.facts[f].name;
  const Landmark& g2 = graph.landmarks()[graph.find(4)];
  EXPECT_TRUE(g2.is_goal);
  EXPECT_EQ(g2.first_achievers, (std::vector<OperatorId>{3}));
  std::vector<int> gn = g2.greedy_necessary_parents;
  std::sort(gn.begin(), gn.end());
  EXPECT_EQ(gn, (std::vector<int>{graph.find(1), graph.find(2)}));
  EXPECT_TRUE(graph.landmarks()[graph.find(0)].true_in_initial_state);
  EXPECT_EQ(g2.natural_parents.size(), 3u);  // s, a, b
}

// A fact that only one of two achiever paths uses is no landmark.
TEST(LandmarkGraph, AlternativesAreNotLandmarks) {
  testing::TaskBuilder b;
  const FactId s = b.fact("s"), x = b.fact("x"), y = b.fact("y"), g = b.fact("g");
  b.op("via-x", {s}, {x});
  b.op("via-y", {s}, {y});
  b.op("gx", {x}, {g});
  b.op("gy", {y}, {g});
  b.init({s});
  b.goal({g});
  const GroundTask task = b.build();
  const LandmarkGraph graph(task);
  EXPECT_EQ(graph.find(x), -1);
  EXPECT_EQ(graph.find(y), -1);
  EXPECT_GE(graph.find(g), 0);
  EXPECT_EQ(graph.size(), 2);  // s and g
}

// Landmark count: 4 landmarks to reach from the initial state; after o1, 3; reaching a
// landmark is remembered along the path even after it is deleted.
TEST(LandmarkCount, CountsAndRemembersAlongThePath) {
  const GroundTask task = testing::diamond_task();
  LandmarkCountHeuristic h(task, CostType::kOne);
  const auto init = pack(task, {0});
  h.notify_initial_state(StateView(init), 0);
  EXPECT_EQ(h.compute(StateView(init), 0, nullptr), 4);
  const auto after_o1 = pack(task, {0, 1});
  h.notify_transition(0, 0, StateView(after_o1), 1);
  EXPECT_EQ(h.compute(StateView(after_o1), 1, nullptr), 3);
  // A state where a was deleted again (not reachable in this task, but the heuristic only
  // sees the path): a is still needed (greedy-necessary for g1, g2), so it counts again.
  const auto lost_a = pack(task, {0});
  h.notify_transition(1, 1, StateView(lost_a), 2);
  EXPECT_EQ(h.compute(StateView(lost_a), 2, nullptr), 4);
}

// A goal reached and lost again counts again.
TEST(LandmarkCount, LostGoalIsNeededAgain) {
  testing::TaskBuilder b;
  const FactId g = b.fact("g"), h_fact = b.fact("h");
  b.op("add-g", {}, {g});
  b.op("add-h-del-g", {g}, {h_fact}, {g});
  b.init({});
  b.goal({g, h_fact});
  const GroundTask task = b.build();
  LandmarkCountHeuristic h(task, CostType::kOne, false, /*reasonable_orderings=*/false);
  const auto s0 = pack(task, {});
  h.notify_initial_state(StateView(s0), 0);
  EXPECT_EQ(h.compute(StateView(s0), 0, nullptr), 2);
  const auto s1 = pack(task, {g});
  h.notify_transition(0, 0, StateView(s1), 1);
  EXPECT_EQ(h.compute(StateView(s1), 1, nullptr), 1);
  const auto s2 = pack(task, {h_fact});
  h.notify_transition(1, 1, StateView(s2), 2);
  EXPECT_EQ(h.compute(StateView(s2), 2, nullptr), 1);  // g again
}

// The same task with reasonable orderings: the only achiever of goal h deletes goal g, so
// h -> g; g reached first is not remembered (h stays 2), g reached after h is.
TEST(LandmarkCount, GoalReachedTooEarlyIsNotAccepted) {
  testing::TaskBuilder b;
  const FactId g = b.fact("g"), h_fact = b.fact("h");
  b.op("add-g", {}, {g});
  b.op("add-h-del-g", {g}, {h_fact}, {g});
  b.init({});
  b.goal({g, h_fact});
  const GroundTask task = b.build();
  LandmarkCountHeuristic h(task, CostType::kOne);
  const LandmarkGraph& graph = h.graph();
  EXPECT_EQ(graph.num_reasonable_orderings(), 1);
  EXPECT_EQ(graph.landmarks()[graph.find(g)].reasonable_parents,
            (std::vector<int>{graph.find(h_fact)}));
  const auto s0 = pack(task, {});
  h.notify_initial_state(StateView(s0), 0);
  const auto s1 = pack(task, {g});
  h.notify_transition(0, 0, StateView(s1), 1);
  EXPECT_EQ(h.compute(StateView(s1), 1, nullptr), 2);
  const auto s2 = pack(task, {h_fact});
  h.notify_transition(1, 1, StateView(s2), 2);
  EXPECT_EQ(h.compute(StateView(s2), 2, nullptr), 1);
  const auto s3 = pack(task, {g, h_fact});
  h.notify_transition(2, 0, StateView(s3), 3);
  EXPECT_EQ(h.compute(StateView(s3), 3, nullptr), 0);
}

// Preferred operators: the applicable achievers of needed landmarks. In the diamond's initial
// state o1 (adds a) and o2 (adds b) are; o3 and o4 are not applicable; none without the option.
TEST(LandmarkCount, PreferredOperatorsAreApplicableAchievers) {
  const GroundTask task = testing::diamond_task();
  const auto init = pack(task, {0});
  LandmarkCountHeuristic plain(task, CostType::kOne);
  EXPECT_FALSE(plain.offers_preferred());
  LandmarkCountHeuristic h(task, CostType::kOne, true);
  EXPECT_TRUE(h.offers_preferred());
  h.notify_initial_state(StateView(init), 0);
  std::vector<OperatorId> preferred;
  EXPECT_EQ(h.compute(StateView(init), 0, &preferred), 4);
  std::sort(preferred.begin(), preferred.end());
  preferred.erase(std::unique(preferred.begin(), preferred.end()), preferred.end());
  EXPECT_EQ(preferred, (std::vector<OperatorId>{0, 1}));
  // After o1 (a reached), o3 adds g1 and is applicable; o4 still needs b.
  const auto after_o1 = pack(task, {0, 1});
  h.notify_transition(0, 0, StateView(after_o1), 1);
  preferred.clear();
  EXPECT_EQ(h.compute(StateView(after_o1), 1, &preferred), 3);
  std::sort(preferred.begin(), preferred.end());
  EXPECT_EQ(preferred, (std::vector<OperatorId>{1, 2}));
}

// With mutex_orderings: Fast Downward's reasonable orderings (lm_reasonable_orders_hps), with the
// mutex groups in the interference test. A robot at a goes a -> c -> b and works at b; goals
// {done, at-a}. p interferes with the goal at-a when p is mutex with at-a, or every achiever of
// p has an effect mutex with at-a: go a c (the achiever of at-c) deletes at-a, so at-c -> at-a.
// at-b's achiever deletes at-c only, and done's deletes nothing: only the group {at-a, at-b,
// at-c} shows that at-b is mutex with at-a, so at-b -> at-a as well. Nothing orders done
// (Fast Downward leaves out the test through greedy-necessary parents).
TEST(LandmarkGraph, MutexGroupsGiveReasonableOrderings) {
  testing::TaskBuilder b;
  const FactId at_a = b.fact("at a"), at_b = b.fact("at b"), at_c = b.fact("at c"),
               done = b.fact("done");
  b.op("go a c", {at_a}, {at_c}, {at_a});
  b.op("go c b", {at_c}, {at_b}, {at_c});
  b.op("go b a", {at_b}, {at_a}, {at_b});
  b.op("work", {at_b}, {done});
  b.init({at_a});
  b.goal({done, at_a});
  GroundTask task = b.build();
  LandmarkGraphOptions options;
  {
    // By default only goals are ordered, with the delete test: nothing here.
    const LandmarkGraph graph(task, options);
    EXPECT_EQ(graph.num_reasonable_orderings(), 0);
  }
  options.mutex_orderings = true;
  {
    const LandmarkGraph graph(task, options);
    ASSERT_EQ(graph.size(), 4);
    EXPECT_EQ(graph.num_reasonable_orderings(), 1);
    EXPECT_EQ(graph.landmarks()[graph.find(at_a)].reasonable_parents,
              std::vector<int>{graph.find(at_c)});
  }
  task.mutex_groups = {{at_a, at_b, at_c}};
  const LandmarkGraph graph(task, options);
  ASSERT_EQ(graph.size(), 4);
  EXPECT_EQ(graph.num_reasonable_orderings(), 2);
  std::vector<int> parents = graph.landmarks()[graph.find(at_a)].reasonable_parents;
  std::sort(parents.begin(), parents.end());
  std::vector<int> expected{graph.find(at_b), graph.find(at_c)};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(parents, expected);
  EXPECT_TRUE(graph.landmarks()[graph.find(done)].reasonable_parents.empty());

  // Landmark count (Fast Downward's past/future statuses) along a -> c -> b: at-a holds at the
  // start but is ordered after at-b and at-c, which do not, so it is to be reached again.
  LandmarkCountHeuristic h(task, CostType::kOne, false, true, true);
  const auto s0 = pack(task, {at_a}), s1 = pack(task, {at_c}), s2 = pack(task, {at_b});
  h.notify_initial_state(StateView(s0), 0);
  EXPECT_EQ(h.compute(StateView(s0), 0, nullptr), 4);  // at-c, at-b, done, at-a again
  h.notify_transition(0, 0, StateView(s1), 1);
  EXPECT_EQ(h.compute(StateView(s1), 1, nullptr), 3);  // at-b, done, at-a (a goal, lost)
  h.notify_transition(1, 1, StateView(s2), 2);
  EXPECT_EQ(h.compute(StateView(s2), 2, nullptr), 2);  // done, at-a
}

// Dead end from the landmark heuristic: a goal true initially that an operator deletes and
// nothing adds must be reached again and cannot be; h^FF would see it too, but landmark count
// alone proves it.
TEST(LandmarkCount, LostGoalWithoutAchieverIsADeadEnd) {
  testing::TaskBuilder b;
  const FactId keep = b.fact("intact"), g = b.fact("g");
  b.op("break", {keep}, {}, {keep});
  b.op("reach", {}, {g});
  b.init({keep});
  b.goal({keep, g});
  const GroundTask task = b.build();
  LandmarkCountHeuristic h(task, CostType::kOne);
  const auto s0 = pack(task, {keep}), s1 = pack(task, {});
  h.notify_initial_state(StateView(s0), 0);
  EXPECT_EQ(h.compute(StateView(s0), 0, nullptr), 1);  // g
  h.notify_transition(0, 0, StateView(s1), 1);
  EXPECT_EQ(h.compute(StateView(s1), 1, nullptr), kDeadEnd);
}

}  // namespace
}  // namespace fleetplan::planner
