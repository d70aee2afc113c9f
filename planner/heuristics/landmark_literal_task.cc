#include "planner/heuristics/landmark_literal_task.h"

#include <algorithm>

namespace fleetplan::planner {

std::vector<int> LiteralTask::literals(const Condition& c) const {
  std::vector<int> out = c.pos;
  for (FactId f : c.neg) {
    if (!task_->facts[f].is_derived) out.push_back(negation(f));
  }
  return out;
}

LiteralTask::LiteralTask(const GroundTask& task, const std::vector<FactId>& init)
    : task_(&task), num_facts_(task.num_facts()), num_props_(2 * task.num_facts()) {
  for (OperatorId o = 0; o < task.num_operators(); ++o) {
    const GroundOperator& op = task.operators[o];
    std::vector<int> sure_adds, effects;
    for (const GroundEffect& e : op.effects) {
      if (e.is_add && e.condition.empty()) sure_adds.push_back(e.fact);
    }
    std::sort(sure_adds.begin(), sure_adds.end());
    for (const GroundEffect& e : op.effects) {
      if (!e.condition.empty()) continue;
      // A delete of a fact the operator surely adds does nothing (the add wins).
      if (e.is_add) {
        effects.push_back(e.fact);
      } else if (!std::binary_search(sure_adds.begin(), sure_adds.end(), e.fact)) {
        effects.push_back(negation(e.fact));
      }
    }
    int fired = -1;
    if (std::any_of(op.effects.begin(), op.effects.end(),
                    [](const GroundEffect& e) { return !e.condition.empty(); })) {
      fired = num_props_++;
      effects.push_back(fired);
    }
    std::sort(effects.begin(), effects.end());
    effects.erase(std::unique(effects.begin(), effects.end()), effects.end());
    main_op_.push_back(static_cast<int>(ops_.size()));
    add_op(literals(op.precondition), std::move(effects), o, false);
    if (fired < 0) continue;
    for (const GroundEffect& e : op.effects) {
      if (e.condition.empty()) continue;
      if (!e.is_add && std::binary_search(sure_adds.begin(), sure_adds.end(), e.fact)) continue;
      std::vector<int> pre = literals(e.condition);
      pre.push_back(fired);
      add_op(std::move(pre), {e.is_add ? e.fact : negation(e.fact)}, o, true);
    }
  }
  for (const GroundAxiom& ax : task.axioms) add_op(literals(ax.body), {ax.head}, -1, false);

  std::vector<char> in_init(num_facts_, 0);
  for (FactId f : init) in_init[f] = 1;
  for (FactId f = 0; f < num_facts_; ++f) {
    if (in_init[f]) {
      initial_.push_back(f);
    } else if (!task.facts[f].is_derived) {
      initial_.push_back(negation(f));
    }
  }

  consumer_offsets_.assign(num_props_ + 1, 0);
  for (int p : pre_) ++consumer_offsets_[p + 1];
  for (int p = 0; p < num_props_; ++p) consumer_offsets_[p + 1] += consumer_offsets_[p];
  consumers_.resize(pre_.size());
  std::vector<int> fill(consumer_offsets_.begin(), consumer_offsets_.end() - 1);
  achievers_.assign(num_props_, {});
  for (int i = 0; i < static_cast<int>(ops_.size()); ++i) {
    const LiteralOperator& op = ops_[i];
    for (int k = op.pre_begin; k < op.pre_end; ++k) consumers_[fill[pre_[k]]++] = i;
    for (int k = op.eff_begin; k < op.eff_end; ++k) achievers_[eff_[k]].push_back(i);
    if (op.pre_begin == op.pre_end) unconditioned_.push_back(i);
  }
}

void LiteralTask::add_op(std::vector<int> pre, std::vector<int> eff, OperatorId op,
                         bool conditional) {
  std::sort(pre.begin(), pre.end());
  pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
  LiteralOperator r;
  r.pre_begin = static_cast<int>(pre_.size());
  pre_.insert(pre_.end(), pre.begin(), pre.end());
  r.pre_end = static_cast<int>(pre_.size());
  r.eff_begin = static_cast<int>(eff_.size());
  eff_.insert(eff_.end(), eff.begin(), eff.end());
  r.eff_end = static_cast<int>(eff_.size());
  r.op = op;
  r.is_conditional = conditional;
  ops_.push_back(r);
}

}  // namespace fleetplan::planner
