// Small GroundTasks built by hand for the heuristic and search tests, and an independent
// plan simulator (std::set based, so it does not share code with the search under test).
#pragma once

#include <set>
#include <string>
#include <vector>

#include "planner/ground_task.h"

namespace fleetplan::planner::testing {

class TaskBuilder {
 public:
  FactId fact(const std::string& name, bool derived = false) {
    task_.facts.push_back({"(" + name + ")", -1, {}, derived});
    return task_.num_facts() - 1;
  }
  // An operator with positive/negative preconditions, unconditional adds and deletes.
  OperatorId op(const std::string& name, std::vector<FactId> pre, std::vector<FactId> adds,
                std::vector<FactId> dels = {}, int cost = 1, std::vector<FactId> neg = {}) {
    GroundOperator o;
    o.name = "(" + name + ")";
    o.precondition = {sorted(pre), sorted(neg)};
    for (FactId f : adds) o.effects.push_back({{}, f, true});
    for (FactId f : dels) o.effects.push_back({{}, f, false});
    o.cost = cost;
    if (cost != 1) task_.has_action_costs = true;
    task_.operators.push_back(o);
    return task_.num_operators() - 1;
  }
  void conditional_effect(OperatorId o, std::vector<FactId> cond_pos, FactId fact, bool is_add,
                          std::vector<FactId> cond_neg = {}) {
    task_.operators[o].effects.push_back({{sorted(cond_pos), sorted(cond_neg)}, fact, is_add});
  }
  void axiom(FactId head, std::vector<FactId> pos, std::vector<FactId> neg, int layer) {
    task_.axioms.push_back({{sorted(pos), sorted(neg)}, head, layer});
    task_.num_axiom_layers = std::max(task_.num_axiom_layers, layer + 1);
  }
  void init(std::vector<FactId> facts) { task_.initial_state = sorted(facts); }
  void goal(std::vector<FactId> pos, std::vector<FactId> neg = {}) {
    task_.goal = {sorted(pos), sorted(neg)};
  }
  void set_action_costs(bool on) { task_.has_action_costs = on; }
  GroundTask build() const { return task_; }

 private:
  static std::vector<FactId> sorted(std::vector<FactId> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
  }
  GroundTask task_;
};

// The worked example of the heuristic tests (values derived by hand in heuristics_test.cc):
//   o1: s -> a (cost 1)   o2: s -> b (cost 2)   o3: a -> g1 (cost 3)   o4: a, b -> g2 (cost 1)
//   init {s}, goal {g1, g2}; the optimal plan uses all four operators: cost 7.
inline GroundTask diamond_task() {
  TaskBuilder b;
  const FactId s = b.fact("s"), a = b.fact("a"), bb = b.fact("b"), g1 = b.fact("g1"),
               g2 = b.fact("g2");
  b.op("o1", {s}, {a}, {}, 1);
  b.op("o2", {s}, {bb}, {}, 2);
  b.op("o3", {a}, {g1}, {}, 3);
  b.op("o4", {a, bb}, {g2}, {}, 1);
  b.set_action_costs(true);
  b.init({s});
  b.goal({g1, g2});
  return b.build();
}

// One robot, two rooms, n balls in room A to carry to room B, one ball at a time.
// Optimal plan: pick, move, drop per ball and a move back between balls: 4n - 1 steps.
inline GroundTask transport_task(int n) {
  TaskBuilder b;
  const FactId robot_a = b.fact("robot-at a"), robot_b = b.fact("robot-at b"),
               free = b.fact("free");
  std::vector<FactId> in_a, in_b, held;
  for (int i = 0; i < n; ++i) {
    in_a.push_back(b.fact("at ball" + std::to_string(i) + " a"));
    in_b.push_back(b.fact("at ball" + std::to_string(i) + " b"));
    held.push_back(b.fact("carry ball" + std::to_string(i)));
  }
  b.op("move a b", {robot_a}, {robot_b}, {robot_a});
  b.op("move b a", {robot_b}, {robot_a}, {robot_b});
  for (int i = 0; i < n; ++i) {
    const std::string ball = "ball" + std::to_string(i);
    b.op("pick " + ball + " a", {robot_a, in_a[i], free}, {held[i]}, {in_a[i], free});
    b.op("pick " + ball + " b", {robot_b, in_b[i], free}, {held[i]}, {in_b[i], free});
    b.op("drop " + ball + " a", {robot_a, held[i]}, {in_a[i], free}, {held[i]});
    b.op("drop " + ball + " b", {robot_b, held[i]}, {in_b[i], free}, {held[i]});
  }
  std::vector<FactId> init = in_a;
  init.push_back(robot_a);
  init.push_back(free);
  b.init(init);
  b.goal(in_b);
  return b.build();
}

// Executes `plan` with set semantics (derived facts by naive fixpoint); true if every
// precondition holds and the goal is reached.
inline bool simulate(const GroundTask& task, const std::vector<OperatorId>& plan) {
  const auto derive = [&](std::set<FactId>& s) {
    for (FactId f = 0; f < task.num_facts(); ++f) {
      if (task.facts[f].is_derived) s.erase(f);
    }
    for (int layer = 0; layer < task.num_axiom_layers; ++layer) {
      for (bool changed = true; changed;) {
        changed = false;
        for (const GroundAxiom& ax : task.axioms) {
          if (ax.layer != layer || s.count(ax.head)) continue;
          bool ok = true;
          for (FactId f : ax.body.pos) ok = ok && s.count(f);
          for (FactId f : ax.body.neg) ok = ok && !s.count(f);
          if (ok) changed = s.insert(ax.head).second || changed;
        }
      }
    }
  };
  const auto holds = [](const std::set<FactId>& s, const Condition& c) {
    for (FactId f : c.pos) {
      if (!s.count(f)) return false;
    }
    for (FactId f : c.neg) {
      if (s.count(f)) return false;
    }
    return true;
  };
  std::set<FactId> state(task.initial_state.begin(), task.initial_state.end());
  derive(state);
  for (OperatorId o : plan) {
    const GroundOperator& op = task.operators[o];
    if (!holds(state, op.precondition)) return false;
    std::set<FactId> next = state;
    for (const GroundEffect& e : op.effects) {
      if (!e.is_add && holds(state, e.condition)) next.erase(e.fact);
    }
    for (const GroundEffect& e : op.effects) {
      if (e.is_add && holds(state, e.condition)) next.insert(e.fact);
    }
    derive(next);
    state = std::move(next);
  }
  return holds(state, task.goal);
}

}  // namespace fleetplan::planner::testing
