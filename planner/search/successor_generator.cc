#include "planner/search/successor_generator.h"

#include <algorithm>

namespace fleetplan::planner {

SuccessorGenerator::SuccessorGenerator(const GroundTask& task) : task_(task) {
  std::vector<OperatorId> order(task.num_operators());
  for (OperatorId o = 0; o < task.num_operators(); ++o) order[o] = o;
  std::stable_sort(order.begin(), order.end(), [&](OperatorId a, OperatorId b) {
    return task.operators[a].precondition.pos < task.operators[b].precondition.pos;
  });
  build(order.begin(), order.end(), 0);
}

int SuccessorGenerator::build(std::vector<OperatorId>::const_iterator begin,
                              std::vector<OperatorId>::const_iterator end, std::size_t depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  const auto pre = [&](OperatorId o) -> const std::vector<FactId>& {
    return task_.operators[o].precondition.pos;
  };
  // Sorted lexicographically: operators whose precondition ends at `depth` come first, then
  // contiguous groups sharing the fact at `depth`.
  auto it = begin;
  while (it != end && pre(*it).size() == depth) nodes_[index].operators.push_back(*it++);
  while (it != end) {
    const FactId fact = pre(*it)[depth];
    auto group_end = it;
    while (group_end != end && pre(*group_end)[depth] == fact) ++group_end;
    const int child = build(it, group_end, depth + 1);
    nodes_[index].children.emplace_back(fact, child);
    it = group_end;
  }
  return index;
}

void SuccessorGenerator::applicable_operators(const StateView& state,
                                              std::vector<OperatorId>& out) const {
  stack_.assign(1, 0);
  while (!stack_.empty()) {
    const Node& node = nodes_[stack_.back()];
    stack_.pop_back();
    for (OperatorId o : node.operators) {
      bool ok = true;
      for (FactId f : task_.operators[o].precondition.neg) ok = ok && !state.test(f);
      if (ok) out.push_back(o);
    }
    for (const auto& [fact, child] : node.children) {
      if (state.test(fact)) stack_.push_back(child);
    }
  }
}

}  // namespace fleetplan::planner
