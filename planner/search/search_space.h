// Search nodes: per registered state its status, g values and parent pointer, for duplicate
// handling, reopening and plan extraction.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "planner/ground_task.h"
#include "planner/search/state_registry.h"

namespace fleetplan::planner {

enum class NodeStatus : std::uint8_t { kNew, kOpen, kClosed, kDead };

struct SearchNode {
  long long g = 0;       // under the search's cost type
  long long real_g = 0;  // under the task's costs
  StateId parent = kNoState;
  OperatorId op = -1;
  NodeStatus status = NodeStatus::kNew;
};

class SearchSpace {
 public:
  SearchNode& operator[](StateId id) {
    if (id >= static_cast<StateId>(nodes_.size())) {
      nodes_.resize(std::max<std::size_t>(id + 1, nodes_.size() * 3 / 2));
    }
    return nodes_[id];
  }

  // The operators on the path from the initial state to `goal`, in order.
  std::vector<OperatorId> trace_path(StateId goal) {
    std::vector<OperatorId> plan;
    for (StateId s = goal; (*this)[s].parent != kNoState; s = (*this)[s].parent) {
      plan.push_back((*this)[s].op);
    }
    std::reverse(plan.begin(), plan.end());
    return plan;
  }
  std::size_t memory_bytes() const { return nodes_.capacity() * sizeof(SearchNode); }

 private:
  std::vector<SearchNode> nodes_;
};

}  // namespace fleetplan::planner
