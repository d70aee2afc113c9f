#include "planner/ground/h2_pruning.h"

#include <algorithm>
#include <boost/dynamic_bitset.hpp>

namespace fleetplan::planner {

namespace {

bool has_conditional_effects(const GroundTask& task) {
  for (const auto& op : task.operators) {
    for (const auto& e : op.effects) {
      if (!e.condition.empty()) return true;
    }
  }
  return false;
}

class PairReachability {
 public:
  explicit PairReachability(const GroundTask& task)
      : task_(task), n_(static_cast<std::size_t>(task.num_facts())), pairs_(n_) {
    for (auto& row : pairs_) row.resize(n_);
    for (FactId a : task.initial_state) {
      for (FactId b : task.initial_state) pairs_[a].set(b);
    }
  }

  // (f, f) stands for "f is reachable".
  bool reachable(FactId a, FactId b) const { return pairs_[a].test(b); }

  bool applicable(const GroundOperator& op) const {
    const auto& pre = op.precondition.pos;
    for (std::size_t i = 0; i < pre.size(); ++i) {
      for (std::size_t j = i; j < pre.size(); ++j) {
        if (!reachable(pre[i], pre[j])) return false;
      }
    }
    return true;
  }

  void run() {
    boost::dynamic_bitset<> keep(n_);
    for (bool changed = true; changed;) {
      changed = false;
      for (const auto& op : task_.operators) {
        if (!applicable(op)) continue;
        std::vector<FactId> adds, dels;
        for (const auto& e : op.effects) (e.is_add ? adds : dels).push_back(e.fact);
        // Facts that may hold together with the whole precondition and survive the operator.
        keep.set();
        for (FactId p : op.precondition.pos) keep &= pairs_[p];
        if (op.precondition.pos.empty()) {
          for (std::size_t f = 0; f < n_; ++f) keep[f] = pairs_[f].test(f);
        }
        for (FactId d : dels) keep.reset(d);
        for (FactId a : adds) keep.reset(a);
        for (FactId a : adds) {
          for (FactId b : adds) changed |= set_pair(a, b);
          if (!keep.is_subset_of(pairs_[a])) {
            boost::dynamic_bitset<> fresh = keep - pairs_[a];
            pairs_[a] |= keep;
            for (auto q = fresh.find_first(); q != fresh.npos; q = fresh.find_next(q)) {
              pairs_[q].set(a);
            }
            changed = true;
          }
        }
      }
    }
  }

 private:
  bool set_pair(FactId a, FactId b) {
    if (pairs_[a].test(b)) return false;
    pairs_[a].set(b);
    pairs_[b].set(a);
    return true;
  }

  const GroundTask& task_;
  std::size_t n_;
  std::vector<boost::dynamic_bitset<>> pairs_;
};

}  // namespace

H2Statistics remove_h2_unreachable(GroundTask& task, const H2Options& options) {
  H2Statistics stats;
  const double work = static_cast<double>(task.num_operators()) * task.num_facts();
  if (work > options.max_work || !task.axioms.empty() || has_conditional_effects(task)) {
    return stats;
  }
  stats.ran = true;
  PairReachability reach(task);
  reach.run();
  const auto before = task.operators.size();
  std::erase_if(task.operators, [&](const GroundOperator& op) { return !reach.applicable(op); });
  stats.operators_removed = before - task.operators.size();
  return stats;
}

}  // namespace fleetplan::planner
