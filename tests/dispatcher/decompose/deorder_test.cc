#include "dispatcher/decompose/deorder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

namespace fleetplan::dispatcher {
namespace {

using planner::Condition;
using planner::FactId;
using planner::GroundEffect;
using planner::GroundOperator;
using planner::GroundTask;

GroundTask with_facts(int n) {
  GroundTask t;
  for (int i = 0; i < n; ++i) t.facts.push_back({"f" + std::to_string(i), -1, {}, false});
  return t;
}

GroundOperator op(std::vector<FactId> pre, std::vector<FactId> add, std::vector<FactId> del,
                  std::vector<FactId> pre_neg = {}) {
  GroundOperator o;
  o.precondition.pos = std::move(pre);
  o.precondition.neg = std::move(pre_neg);
  for (FactId f : add) o.effects.push_back({{}, f, true});
  for (FactId f : del) o.effects.push_back({{}, f, false});
  return o;
}

// Executes ops in the given order from init; returns false if a precondition fails.
bool execute(const GroundTask& t, const std::vector<int>& plan, const std::vector<int>& order,
             std::set<FactId>& state) {
  state = std::set<FactId>(t.initial_state.begin(), t.initial_state.end());
  for (int step : order) {
    const GroundOperator& o = t.operators[plan[step]];
    for (FactId f : o.precondition.pos) if (!state.count(f)) return false;
    for (FactId f : o.precondition.neg) if (state.count(f)) return false;
    std::vector<std::pair<FactId, bool>> changes;
    for (const auto& e : o.effects) {
      bool fires = true;
      for (FactId f : e.condition.pos) fires = fires && state.count(f);
      for (FactId f : e.condition.neg) fires = fires && !state.count(f);
      if (fires) changes.emplace_back(e.fact, e.is_add);
    }
    for (auto [f, add] : changes) if (!add) state.erase(f);
    for (auto [f, add] : changes) if (add) state.insert(f);
  }
  return true;
}

bool respects(const std::vector<int>& order, const PartialOrder& po) {
  std::vector<int> pos(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) pos[order[k]] = static_cast<int>(k);
  return std::all_of(po.edges.begin(), po.edges.end(),
                     [&](auto e) { return pos[e.first] < pos[e.second]; });
}

TEST(Deorder, IndependentChainsStayUnordered) {
  // Two robots each drive a -> b: nothing links the chains.
  GroundTask t = with_facts(4);  // 0 r1@a, 1 r1@b, 2 r2@a, 3 r2@b
  t.initial_state = {0, 2};
  t.operators = {op({0}, {1}, {0}), op({2}, {3}, {2})};
  const PartialOrder po = deorder(t, {0, 1});
  EXPECT_EQ(po.steps, 2);
  EXPECT_TRUE(po.edges.empty());
}

TEST(Deorder, CausalLinkAndThreatOrderSteps) {
  // 0 pick needs can@conveyor, adds can-held; 1 move needs can-held; 2 other pick deletes
  // can@conveyor... threat to nothing after step 0 is done? It is: step 0 reads can@conveyor.
  GroundTask t = with_facts(3);  // 0 can@conveyor, 1 held, 2 delivered
  t.initial_state = {0};
  t.operators = {op({0}, {1}, {0}), op({1}, {2}, {1})};
  const PartialOrder po = deorder(t, {0, 1});
  EXPECT_EQ(po.edges, (std::vector<std::pair<int, int>>{{0, 1}}));
}

TEST(Deorder, RedundantEdgesAreRemoved) {
  // a -> b -> c, and a also supports c directly: the direct edge is implied.
  GroundTask t = with_facts(3);
  t.operators = {op({}, {0}, {}), op({0}, {1}, {}), op({0, 1}, {2}, {})};
  const PartialOrder po = deorder(t, {0, 1, 2});
  EXPECT_EQ(po.edges, (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}}));
}

TEST(Deorder, NegativeConditionsAndDerivedFactsOrder) {
  GroundTask t = with_facts(3);  // 0 door-open, 1 alarm (derived from 0), 2 done
  t.facts[1].is_derived = true;
  t.axioms = {{{{0}, {}}, 1, 0}};
  // step 0 closes the door (deletes 0); step 1 needs "not alarm" (derived from door-open).
  t.initial_state = {0};
  t.operators = {op({0}, {}, {0}), op({}, {2}, {}, {1})};
  const PartialOrder po = deorder(t, {0, 1});
  EXPECT_EQ(po.edges, (std::vector<std::pair<int, int>>{{0, 1}}));
}

// Property: on random tasks and random executable plans, every linearisation of the partial
// order executes and ends in the same state as the plan.
TEST(Deorder, EveryLinearisationOfRandomPlansIsEquivalent) {
  std::mt19937 rng(7);
  int plans_checked = 0, total_edges = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int facts = 5;
    GroundTask t = with_facts(facts);
    std::uniform_int_distribution<int> fact(0, facts - 1), coin(0, 2);
    for (int o = 0; o < 10; ++o) {
      GroundOperator g;
      for (int f = 0; f < facts; ++f) {
        int c = coin(rng);
        if (c == 0 && coin(rng) == 0) g.precondition.pos.push_back(f);
        if (c == 1 && coin(rng) == 0) g.precondition.neg.push_back(f);
      }
      int writes = 1 + coin(rng) % 2;
      for (int w = 0; w < writes; ++w) {
        GroundEffect e;
        e.fact = fact(rng);
        e.is_add = coin(rng) != 0;
        if (coin(rng) == 0) e.condition.pos.push_back(fact(rng));
        g.effects.push_back(e);
      }
      t.operators.push_back(g);
    }
    for (int f = 0; f < facts; ++f) if (coin(rng) == 0) t.initial_state.push_back(f);
    // A random executable plan of up to 6 steps.
    std::vector<int> plan;
    std::set<FactId> state;
    std::vector<int> order;
    for (int step = 0; step < 6; ++step) {
      std::vector<int> candidates(t.operators.size());
      std::iota(candidates.begin(), candidates.end(), 0);
      std::shuffle(candidates.begin(), candidates.end(), rng);
      for (int c : candidates) {
        std::vector<int> p = plan;
        p.push_back(c);
        std::vector<int> id(p.size());
        std::iota(id.begin(), id.end(), 0);
        std::set<FactId> s;
        if (execute(t, p, id, s)) {
          plan = p;
          break;
        }
      }
    }
    std::vector<int> identity(plan.size());
    std::iota(identity.begin(), identity.end(), 0);
    std::set<FactId> final_state;
    ASSERT_TRUE(execute(t, plan, identity, final_state));
    const PartialOrder po = deorder(t, plan);
    total_edges += static_cast<int>(po.edges.size());
    std::vector<int> perm = identity;
    do {
      if (!respects(perm, po)) continue;
      std::set<FactId> s;
      ASSERT_TRUE(execute(t, plan, perm, s)) << "trial " << trial;
      ASSERT_EQ(s, final_state) << "trial " << trial;
    } while (std::next_permutation(perm.begin(), perm.end()));
    ++plans_checked;
  }
  EXPECT_EQ(plans_checked, 300);
  EXPECT_GT(total_edges, 0);  // the property is not vacuous
}

}  // namespace
}  // namespace fleetplan::dispatcher
