#include "planner/search/heuristic_set.h"

#include <algorithm>

namespace fleetplan::planner {

HeuristicSet::HeuristicSet(const std::vector<Heuristic*>& heuristics,
                           const std::vector<Heuristic*>& preferred, int num_operators)
    : heuristics_(heuristics),
      preferred_(preferred),
      values_(heuristics.size(), 0),
      preferred_flag_(num_operators, 0) {
  for (Heuristic* h : heuristics_) {
    gives_preferred_.push_back(std::find(preferred.begin(), preferred.end(), h) !=
                                   preferred.end() &&
                               h->offers_preferred());
  }
}

bool HeuristicSet::evaluate(const StateView& state, StateId id, bool want_preferred) {
  for (OperatorId o : preferred_ops_) preferred_flag_[o] = 0;
  preferred_ops_.clear();
  for (std::size_t i = 0; i < heuristics_.size(); ++i) {
    auto* out = want_preferred && gives_preferred_[i] ? &preferred_ops_ : nullptr;
    values_[i] = heuristics_[i]->compute(state, id, out);
    if (values_[i] == kDeadEnd) {
      preferred_ops_.clear();
      return false;
    }
  }
  std::sort(preferred_ops_.begin(), preferred_ops_.end());
  preferred_ops_.erase(std::unique(preferred_ops_.begin(), preferred_ops_.end()),
                       preferred_ops_.end());
  for (OperatorId o : preferred_ops_) preferred_flag_[o] = 1;
  return true;
}

std::string HeuristicSet::dead_end_names(const StateView& state, StateId id) {
  std::string names;
  bool found = false;
  for (std::size_t i = 0; i < heuristics_.size(); ++i) {
    // values_ past the first dead end are those of an earlier state.
    const bool dead =
        found ? heuristics_[i]->compute(state, id, nullptr) == kDeadEnd : values_[i] == kDeadEnd;
    if (!dead) continue;
    found = true;
    names += (names.empty() ? "" : ", ") + heuristics_[i]->name();
  }
  return names;
}

std::string initial_dead_end_message(HeuristicSet& set, const StateView& state, StateId id) {
  const std::string names = set.dead_end_names(state, id);
  std::string message =
      "proved unsolvable: the initial state is a dead end of the delete relaxation";
  if (!names.empty()) message += " (" + names + ")";
  return message;
}

void HeuristicSet::notify_initial_state(const StateView& state, StateId id) {
  for (Heuristic* h : heuristics_) h->notify_initial_state(state, id);
}

void HeuristicSet::notify_transition(StateId parent, OperatorId op, const StateView& child,
                                     StateId child_id) {
  for (Heuristic* h : heuristics_) h->notify_transition(parent, op, child, child_id);
}

}  // namespace fleetplan::planner
