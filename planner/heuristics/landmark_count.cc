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
      scratch_(2 * words_) {}

// Per state: words_ words of "past" (reached on the path so far), then words_ of "future"
// (still to be reached, or to be reached again), as Fast Downward's landmark status manager.
StateWord* LandmarkCountHeuristic::past(int state_id) {
  if (state_id >= static_cast<int>(has_past_.size())) {
    const std::size_t n = std::max<std::size_t>(state_id + 1, has_past_.size() * 2);
    has_past_.resize(n, 0);
    past_.resize(n * 2 * words_, 0);
  }
  return past_.data() + static_cast<std::size_t>(state_id) * 2 * words_;
}

void LandmarkCountHeuristic::notify_initial_state(const StateView& state, int state_id) {
  StateWord* bits = past(state_id);
  std::fill(bits, bits + 2 * words_, 0);
  const std::span<StateWord> past_bits{bits, std::size_t(words_)};
  const std::span<StateWord> future_bits{bits + words_, std::size_t(words_)};
  const auto& lms = graph_.landmarks();
  for (int i = 0; i < graph_.size(); ++i) {
    const Landmark& lm = lms[i];
    if (lm.holds(state)) {
      set_bit(past_bits, i);
      // True initially but ordered after a landmark that is not: to be reached again (as Fast
      // Downward's status manager; a natural ordering into it only in unsolvable tasks).
      const auto false_now = [&](int p) { return !lms[p].holds(state); };
      if (std::any_of(lm.natural_parents.begin(), lm.natural_parents.end(), false_now) ||
          std::any_of(lm.greedy_necessary_parents.begin(), lm.greedy_necessary_parents.end(),
                      false_now) ||
          (reasonable_orderings_ && std::any_of(lm.reasonable_parents.begin(),
                                                lm.reasonable_parents.end(), false_now))) {
        set_bit(future_bits, i);
      }
    } else {
      set_bit(future_bits, i);
    }
  }
  has_past_[state_id] = 1;
}

void LandmarkCountHeuristic::notify_transition(int parent_id, OperatorId, const StateView& child,
                                               int child_id) {
  if (!has_past(parent_id)) return;  // the parent was never notified (should not happen)
  std::copy_n(past(parent_id), 2 * words_, scratch_.begin());
  progress(child);
  const bool seen = has_past(child_id);
  StateWord* bits = past(child_id);  // may reallocate: copy from scratch_ only
  // A state reached by several paths: past on all of them, future on any (as Fast Downward).
  for (int w = 0; w < words_; ++w) bits[w] = seen ? (bits[w] & scratch_[w]) : scratch_[w];
  for (int w = words_; w < 2 * words_; ++w) {
    bits[w] = seen ? (bits[w] | scratch_[w]) : scratch_[w];
  }
  has_past_[child_id] = 1;
}

// Fast Downward's progression (landmark_status_manager.cc), on scratch_ (the parent's statuses):
// a landmark true now is past and no longer future; then goals false now, greedy-necessary
// parents false now of a child not yet past, and heads of reasonable orderings whose tail is
// not past become future. Future stays set until the landmark holds again.
void LandmarkCountHeuristic::progress(const StateView& state) {
  const auto& lms = graph_.landmarks();
  const std::span<StateWord> past_bits{scratch_.data(), std::size_t(words_)};
  const std::span<StateWord> future_bits{scratch_.data() + words_, std::size_t(words_)};
  holds_.assign(graph_.size(), 0);
  for (int i = 0; i < graph_.size(); ++i) {
    if (!lms[i].holds(state)) continue;
    holds_[i] = 1;
    set_bit(past_bits, i);
    clear_bit(future_bits, i);
  }
  const StateView past_view(past_bits);
  const StateView future_view(future_bits);
  for (int i = 0; i < graph_.size(); ++i) {
    if (lms[i].is_goal && !holds_[i]) set_bit(future_bits, i);
  }
  for (int tail = 0; tail < graph_.size(); ++tail) {
    if (holds_[tail] || future_view.test(tail)) continue;
    for (int head : lms[tail].greedy_necessary_children) {
      if (!past_view.test(head)) {
        set_bit(future_bits, tail);
        break;
      }
    }
  }
  if (!reasonable_orderings_) return;
  for (int head = 0; head < graph_.size(); ++head) {
    for (int tail : lms[head].reasonable_parents) {
      if (!past_view.test(tail)) {
        set_bit(future_bits, head);
        break;
      }
    }
  }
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

int LandmarkCountHeuristic::compute(const StateView& state, int state_id,
                                    std::vector<OperatorId>* preferred) {
  if (!graph_.goal_reachable()) return kDeadEnd;
  if (!has_past(state_id)) notify_initial_state(state, state_id);
  const StateView reached({past(state_id), std::size_t(words_)});
  const StateView future({past(state_id) + words_, std::size_t(words_)});
  long long h = 0;
  const auto& lms = graph_.landmarks();
  for (int i = 0; i < graph_.size(); ++i) {
    const Landmark& lm = lms[i];
    if (!future.test(i)) continue;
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
