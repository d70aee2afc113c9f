#include "planner/heuristics/landmark_count.h"

#include <algorithm>

namespace fleetplan::planner {

LandmarkCountHeuristic::LandmarkCountHeuristic(const GroundTask& task, CostType cost_type)
    : task_(&task),
      graph_(task, LandmarkGraphOptions{cost_type}),
      words_(std::max(1, words_for_facts(graph_.size()))),
      scratch_(words_) {}

StateWord* LandmarkCountHeuristic::past(int state_id) {
  if (state_id >= static_cast<int>(has_past_.size())) {
    const std::size_t n = std::max<std::size_t>(state_id + 1, has_past_.size() * 2);
    has_past_.resize(n, 0);
    past_.resize(n * words_, 0);
  }
  return past_.data() + static_cast<std::size_t>(state_id) * words_;
}

void LandmarkCountHeuristic::notify_initial_state(const StateView& state, int state_id) {
  StateWord* bits = past(state_id);
  std::fill(bits, bits + words_, 0);
  for (int i = 0; i < graph_.size(); ++i) {
    if (state.test(graph_.landmarks()[i].fact)) set_bit({bits, std::size_t(words_)}, i);
  }
  has_past_[state_id] = 1;
}

void LandmarkCountHeuristic::notify_transition(int parent_id, OperatorId, const StateView& child,
                                               int child_id) {
  if (!has_past(parent_id)) return;  // the parent was never notified (should not happen)
  std::copy_n(past(parent_id), words_, scratch_.begin());
  for (int i = 0; i < graph_.size(); ++i) {
    if (child.test(graph_.landmarks()[i].fact)) set_bit(scratch_, i);
  }
  const bool seen = has_past(child_id);
  StateWord* bits = past(child_id);  // may reallocate: copy from scratch_ only
  for (int w = 0; w < words_; ++w) bits[w] = seen ? (bits[w] & scratch_[w]) : scratch_[w];
  has_past_[child_id] = 1;
}

int LandmarkCountHeuristic::compute(const StateView& state, int state_id,
                                    std::vector<OperatorId>*) {
  if (!graph_.goal_reachable()) return kDeadEnd;
  if (!has_past(state_id)) notify_initial_state(state, state_id);
  const StateView reached({past(state_id), std::size_t(words_)});
  long long h = 0;
  const auto& lms = graph_.landmarks();
  for (int i = 0; i < graph_.size(); ++i) {
    const Landmark& lm = lms[i];
    bool needed;
    if (!reached.test(i)) {
      needed = true;
    } else if (state.test(lm.fact)) {
      needed = false;
    } else {
      needed = lm.is_goal;
      for (int child : lm.greedy_necessary_children) {
        needed = needed || !reached.test(child);
      }
    }
    if (!needed) continue;
    if (lm.achievers.empty()) return kDeadEnd;  // must be reached again, and nothing adds it
    h += std::max(lm.min_cost == kDeadEnd ? 1 : lm.min_cost, 1);
  }
  return static_cast<int>(std::min<long long>(h, kDeadEnd - 1));
}

}  // namespace fleetplan::planner
