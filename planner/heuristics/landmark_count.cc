#include "planner/heuristics/landmark_count.h"

#include <algorithm>

namespace fleetplan::planner {

namespace {

LandmarkGraphOptions graph_options(CostType cost_type, bool mutex_orderings) {
  LandmarkGraphOptions options;
  options.cost_type = cost_type;
  options.mutex_orderings = mutex_orderings;
  return options;
}

}  // namespace

LandmarkCountHeuristic::LandmarkCountHeuristic(const GroundTask& task, CostType cost_type,
                                               bool preferred_operators, bool reasonable_orderings,
                                               bool mutex_orderings)
    : LandmarkCountHeuristic(task, graph_options(cost_type, mutex_orderings), preferred_operators,
                             reasonable_orderings) {}

LandmarkCountHeuristic::LandmarkCountHeuristic(const GroundTask& task,
                                               const LandmarkGraphOptions& graph_options,
                                               bool preferred_operators, bool reasonable_orderings)
    : task_(&task),
      preferred_operators_(preferred_operators),
      reasonable_orderings_(reasonable_orderings),
      graph_(task, graph_options),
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
    if (graph_.landmarks()[i].holds(state)) set_bit({bits, std::size_t(words_)}, i);
  }
  has_past_[state_id] = 1;
}

void LandmarkCountHeuristic::notify_transition(int parent_id, OperatorId, const StateView& child,
                                               int child_id) {
  if (!has_past(parent_id)) return;  // the parent was never notified (should not happen)
  std::copy_n(past(parent_id), words_, scratch_.begin());
  accept_true_landmarks(child);
  const bool seen = has_past(child_id);
  StateWord* bits = past(child_id);  // may reallocate: copy from scratch_ only
  for (int w = 0; w < words_; ++w) bits[w] = seen ? (bits[w] & scratch_[w]) : scratch_[w];
  has_past_[child_id] = 1;
}

void LandmarkCountHeuristic::add_applicable_achievers(const Landmark& lm, const StateView& state,
                                                      std::vector<OperatorId>& out) const {
  for (OperatorId o : lm.achievers) {
    const GroundOperator& op = task_->operators[o];
    if (!state.satisfies(op.precondition)) continue;
    for (const GroundEffect& e : op.effects) {
      if (lm.achieved_by(e) && state.satisfies(e.condition)) {
        out.push_back(o);
        break;
      }
    }
  }
}

void LandmarkCountHeuristic::accept_true_landmarks(const StateView& state) {
  const auto& lms = graph_.landmarks();
  std::vector<int>& ordered = ordered_scratch_;
  ordered.clear();
  for (int i = 0; i < graph_.size(); ++i) {
    if (!lms[i].holds(state)) continue;
    if (reasonable_orderings_ && !lms[i].reasonable_parents.empty()) {
      ordered.push_back(i);
    } else {
      set_bit(scratch_, i);
    }
  }
  // Parents first: a parent reached in the same step counts (only goals are ordered, and a
  // goal's parents have no parents of their own in most tasks; one pass is enough for those).
  const StateView accepted(scratch_);
  for (int i : ordered) {
    bool parents_reached = true;
    for (int p : lms[i].reasonable_parents) parents_reached = parents_reached && accepted.test(p);
    if (parents_reached) set_bit(scratch_, i);
  }
}

int LandmarkCountHeuristic::compute(const StateView& state, int state_id,
                                    std::vector<OperatorId>* preferred) {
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
    } else if (lm.holds(state)) {
      needed = false;
    } else {
      needed = lm.is_goal;
      for (int child : lm.greedy_necessary_children) {
        needed = needed || !reached.test(child);
      }
    }
    if (!needed) continue;
    if (lm.achievers.empty()) return kDeadEnd;  // must be reached again, and nothing adds it
    // Never reached, and nothing can reach it before it first holds (as Fast Downward's
    // lmcount: reachability from the initial state, not from this one).
    if (!reached.test(i) && !lm.true_in_initial_state && lm.first_achievers.empty()) {
      return kDeadEnd;
    }
    h += std::max(lm.min_cost == kDeadEnd ? 1 : lm.min_cost, 1);
    if (preferred != nullptr && preferred_operators_) {
      add_applicable_achievers(lm, state, *preferred);
    }
  }
  return static_cast<int>(std::min<long long>(h, kDeadEnd - 1));
}

}  // namespace fleetplan::planner
