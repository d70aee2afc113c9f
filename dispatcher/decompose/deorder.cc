#include "dispatcher/decompose/deorder.h"

#include <algorithm>
#include <boost/dynamic_bitset.hpp>

namespace fleetplan::dispatcher {

namespace {

using planner::FactId;
using planner::GroundTask;

// What one plan step reads and writes, as fact bitsets.
struct StepAccess {
  boost::dynamic_bitset<> pre_pos, pre_neg;  // precondition literals
  boost::dynamic_bitset<> strict;            // read in a way any write affects (see header)
  boost::dynamic_bitset<> adds, dels;        // possible writes
  // Writes that happen whenever the step runs: only these end the search for a causal support
  // (a conditional add may not fire, so an earlier step may be the real support).
  boost::dynamic_bitset<> certain_adds, certain_dels;
};

// For each derived fact, the basic facts its value depends on (through the axioms).
std::vector<boost::dynamic_bitset<>> derived_support(const GroundTask& task) {
  const auto n = static_cast<std::size_t>(task.num_facts());
  std::vector<boost::dynamic_bitset<>> direct(n, boost::dynamic_bitset<>(n));
  for (const auto& axiom : task.axioms) {
    for (FactId f : axiom.body.pos) direct[axiom.head].set(f);
    for (FactId f : axiom.body.neg) direct[axiom.head].set(f);
  }
  // Close over chains of derived facts; a fixpoint because axioms may be recursive.
  std::vector<boost::dynamic_bitset<>> support = direct;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t f = 0; f < n; ++f) {
      if (!task.facts[f].is_derived) continue;
      boost::dynamic_bitset<> next = support[f];
      for (auto g = support[f].find_first(); g != boost::dynamic_bitset<>::npos;
           g = support[f].find_next(g)) {
        if (task.facts[g].is_derived) next |= support[g];
      }
      if (next != support[f]) {
        support[f] = std::move(next);
        changed = true;
      }
    }
  }
  for (std::size_t f = 0; f < n; ++f) {
    for (std::size_t g = 0; g < n; ++g) {
      if (support[f].test(g) && task.facts[g].is_derived) support[f].reset(g);
    }
  }
  return support;
}

StepAccess access_of(const GroundTask& task, const planner::GroundOperator& op,
                     const std::vector<boost::dynamic_bitset<>>& support) {
  const auto n = static_cast<std::size_t>(task.num_facts());
  const boost::dynamic_bitset<> none(n);
  StepAccess a{none, none, none, none, none, none, none};
  auto read = [&](FactId f, boost::dynamic_bitset<>& plain) {
    if (task.facts[f].is_derived) {
      a.strict |= support[f];
    } else {
      plain.set(f);
    }
  };
  for (FactId f : op.precondition.pos) read(f, a.pre_pos);
  for (FactId f : op.precondition.neg) read(f, a.pre_neg);
  for (const auto& e : op.effects) {
    // Whether a conditional effect fires depends on its condition in either direction.
    for (FactId f : e.condition.pos) read(f, a.strict);
    for (FactId f : e.condition.neg) read(f, a.strict);
    (e.is_add ? a.adds : a.dels).set(e.fact);
    if (e.condition.empty()) (e.is_add ? a.certain_adds : a.certain_dels).set(e.fact);
  }
  a.certain_dels -= a.adds;  // the add wins when a step both adds and deletes a fact
  return a;
}

// Keeps only the edges not implied by others. Edges go forward in plan order, so processing
// each step's successors in ascending order sees every intermediate step before the target.
// (Boost.Graph's transitive_reduction renumbers vertices and costs a dense n x n closure.)
std::vector<std::pair<int, int>> reduce(int steps, const std::vector<std::vector<int>>& succ) {
  std::vector<boost::dynamic_bitset<>> reach(steps, boost::dynamic_bitset<>(steps));
  std::vector<std::pair<int, int>> kept;
  for (int i = steps - 1; i >= 0; --i) {
    for (int j : succ[i]) {  // ascending
      if (reach[i].test(j)) continue;
      kept.emplace_back(i, j);
      reach[i].set(j);
      reach[i] |= reach[j];
    }
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace

PartialOrder deorder(const GroundTask& task, const std::vector<planner::OperatorId>& plan) {
  const int steps = static_cast<int>(plan.size());
  const auto support = derived_support(task);
  std::vector<StepAccess> access;
  access.reserve(plan.size());
  for (planner::OperatorId op : plan) access.push_back(access_of(task, task.operators[op], support));

  std::vector<std::vector<int>> succ(steps);
  for (int j = 0; j < steps; ++j) {
    const StepAccess& b = access[j];
    // The last adder (deleter) before j of each fact j needs true (false): its causal support.
    boost::dynamic_bitset<> need_pos = b.pre_pos, need_neg = b.pre_neg;
    for (int i = j - 1; i >= 0; --i) {
      const StepAccess& a = access[i];
      const bool supports = (a.adds & need_pos).any() || (a.dels & need_neg).any();
      need_pos -= a.certain_adds;
      need_neg -= a.certain_dels;
      const bool threatens = (a.pre_pos & b.dels).any() || (a.pre_neg & b.adds).any();
      const bool conflicts = (a.adds & b.dels).any() || (a.dels & b.adds).any();
      const bool strict = (a.strict & (b.adds | b.dels)).any() ||
                          (b.strict & (a.adds | a.dels)).any();
      if (supports || threatens || conflicts || strict) succ[i].push_back(j);
    }
  }
  for (auto& s : succ) std::sort(s.begin(), s.end());
  return {steps, reduce(steps, succ)};
}

}  // namespace fleetplan::dispatcher
