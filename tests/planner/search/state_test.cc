// State registry, successor generator, axiom evaluation and operator application.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>

#include "planner/search/state_model.h"
#include "planner/search/state_registry.h"
#include "tests/planner/heuristics/test_tasks.h"

namespace fleetplan::planner {
namespace {

using testing::TaskBuilder;

TEST(StateRegistry, StoresEachStateOnce) {
  StateRegistry registry(130);  // three words per state
  EXPECT_EQ(registry.words_per_state(), 3);
  std::vector<StateWord> a(3, 0), b(3, 0);
  set_bit(a, 129);
  set_bit(b, 5);
  EXPECT_EQ(registry.insert(a), std::make_pair(StateId{0}, true));
  EXPECT_EQ(registry.insert(b), std::make_pair(StateId{1}, true));
  EXPECT_EQ(registry.insert(a), std::make_pair(StateId{0}, false));
  EXPECT_TRUE(registry.get(0).test(129));
  EXPECT_FALSE(registry.get(0).test(5));
  // Many states force the table to grow; every id must still be found.
  for (int i = 0; i < 5000; ++i) {
    std::vector<StateWord> s(3, 0);
    s[0] = static_cast<StateWord>(i) * 2654435761u;
    s[2] = i;
    registry.insert(s);
  }
  for (int i = 0; i < 5000; ++i) {
    std::vector<StateWord> s(3, 0);
    s[0] = static_cast<StateWord>(i) * 2654435761u;
    s[2] = i;
    EXPECT_FALSE(registry.insert(s).second);
  }
  EXPECT_EQ(registry.size(), 5002);
}

// The successor generator agrees with a scan of every operator, in every reachable state.
TEST(SuccessorGenerator, MatchesNaiveScanOnReachableStates) {
  TaskBuilder b;
  const GroundTask base = testing::transport_task(3);
  GroundTask task = base;
  // Add an operator with a negative precondition and one without precondition.
  task.operators.push_back({"(noop-unless-free)", -1, {}, {{}, {2}}, {}, 1});
  task.operators.push_back({"(anytime)", -1, {}, {}, {}, 1});
  StateModel model(task);
  StateRegistry registry(task.num_facts());
  std::deque<StateId> queue{registry.insert(model.initial_state()).first};
  std::vector<StateWord> next(model.words_per_state());
  int checked = 0;
  while (!queue.empty()) {
    const StateId id = queue.front();
    queue.pop_front();
    std::vector<OperatorId> fast, naive;
    model.applicable_operators(registry.get(id), fast);
    for (OperatorId o = 0; o < task.num_operators(); ++o) {
      if (registry.get(id).satisfies(task.operators[o].precondition)) naive.push_back(o);
    }
    std::sort(fast.begin(), fast.end());
    ASSERT_EQ(fast, naive);
    ++checked;
    for (OperatorId o : fast) {
      model.apply(registry.get(id), o, next);
      const auto [succ, is_new] = registry.insert(next);
      if (is_new) queue.push_back(succ);
    }
  }
  // 2 robot positions x 3 balls each in A, B or carried (at most one carried): 2 * (8 + 12).
  EXPECT_EQ(checked, 40);
}

// Conditional effects see the state before the operator; add wins over delete.
TEST(StateModel, ConditionalEffectsAndAddOverDelete) {
  TaskBuilder b;
  const FactId x = b.fact("x"), y = b.fact("y"), z = b.fact("z");
  const OperatorId o = b.op("o", {}, {z}, {x, z});
  b.conditional_effect(o, {x}, y, true);
  b.conditional_effect(o, {y}, x, true);  // y is false before: must not fire
  b.init({x});
  b.goal({y});
  const GroundTask task = b.build();
  StateModel model(task);
  const auto init = model.initial_state();
  std::vector<StateWord> next(model.words_per_state());
  model.apply(StateView(init), o, next);
  const StateView s(next);
  EXPECT_FALSE(s.test(x));
  EXPECT_TRUE(s.test(y));
  EXPECT_TRUE(s.test(z));  // added and deleted: the add wins
  EXPECT_TRUE(model.is_goal(s));
}

// Two layers: d0 <- a, d0 <- d0' (recursion in a layer), d1 <- b & not d0.
TEST(AxiomEvaluator, StratifiedLayersWithNegation) {
  TaskBuilder b;
  const FactId a = b.fact("a"), bb = b.fact("b"), c = b.fact("c"), d0 = b.fact("d0", true),
               e0 = b.fact("e0", true), d1 = b.fact("d1", true);
  b.axiom(e0, {c}, {}, 0);
  b.axiom(d0, {e0}, {}, 0);
  b.axiom(d0, {a}, {}, 0);
  b.axiom(d1, {bb}, {d0}, 1);
  b.op("del-c", {c}, {}, {c});
  b.init({bb, c});
  b.goal({d1});
  const GroundTask task = b.build();
  StateModel model(task);
  const auto init = model.initial_state();
  EXPECT_TRUE(StateView(init).test(e0));
  EXPECT_TRUE(StateView(init).test(d0));  // via e0, derived in the same layer
  EXPECT_FALSE(StateView(init).test(d1));
  std::vector<StateWord> next(model.words_per_state());
  model.apply(StateView(init), 0, next);  // del-c: e0, d0 false, so d1 true
  EXPECT_FALSE(StateView(next).test(e0));
  EXPECT_FALSE(StateView(next).test(d0));
  EXPECT_TRUE(StateView(next).test(d1));
  EXPECT_TRUE(model.is_goal(StateView(next)));
}

// An axiom counted after a fact of its own layer was derived: u :- closed, s (s derived first,
// by an earlier axiom). Counting and firing in one pass counted s twice - once when u's body was
// counted, once when s left the queue - so u fired with `closed` false. psr-middle p02 was then
// "proved unsolvable": the breakers stayed affected after (wait) opened them.
TEST(AxiomEvaluator, ABodyFactDerivedEarlierInTheLayerIsCountedOnce) {
  TaskBuilder b;
  const FactId closed = b.fact("closed"), fed = b.fact("fed"), s = b.fact("s", true),
               u = b.fact("u", true), affected = b.fact("affected", true);
  b.axiom(s, {fed}, {}, 0);        // fires while the layer's counts are taken
  b.axiom(u, {closed, s}, {}, 0);  // counted after s is already true
  b.axiom(affected, {u}, {}, 0);
  b.op("open", {closed}, {}, {closed});
  b.init({closed, fed});
  b.goal({fed});
  const GroundTask task = b.build();
  StateModel model(task);
  const auto init = model.initial_state();
  EXPECT_TRUE(StateView(init).test(s));
  EXPECT_TRUE(StateView(init).test(u));
  EXPECT_TRUE(StateView(init).test(affected));
  std::vector<StateWord> next(model.words_per_state());
  model.apply(StateView(init), 0, next);  // open: closed false, so u and affected false
  EXPECT_TRUE(StateView(next).test(s));
  EXPECT_FALSE(StateView(next).test(u));
  EXPECT_FALSE(StateView(next).test(affected));
}

}  // namespace
}  // namespace fleetplan::planner
