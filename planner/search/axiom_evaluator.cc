#include "planner/search/axiom_evaluator.h"

namespace fleetplan::planner {

AxiomEvaluator::AxiomEvaluator(const GroundTask& task)
    : axioms_(task.axioms), body_consumers_(task.num_facts()), unsatisfied_(task.axioms.size()) {
  for (FactId f = 0; f < task.num_facts(); ++f) {
    if (task.facts[f].is_derived) derived_facts_.push_back(f);
  }
  int layer = -1;
  for (int i = 0; i < static_cast<int>(axioms_.size()); ++i) {
    while (layer < axioms_[i].layer) {
      layer_begin_.push_back(i);
      ++layer;
    }
    for (FactId f : axioms_[i].body.pos) body_consumers_[f].push_back(i);
  }
  layer_begin_.push_back(static_cast<int>(axioms_.size()));
}

void AxiomEvaluator::evaluate(std::span<StateWord> bits) {
  if (axioms_.empty()) return;
  for (FactId f : derived_facts_) clear_bit(bits, f);
  const StateView view(bits);
  for (std::size_t layer = 0; layer + 1 < layer_begin_.size(); ++layer) {
    const int begin = layer_begin_[layer], end = layer_begin_[layer + 1];
    queue_.clear();
    // Count first, fire afterwards. Every fact of this layer is false while the counts are
    // taken, and each one that becomes true later is queued exactly once, and then counted
    // down in its consumers. Firing during the count would count a fact derived by an earlier
    // axiom twice in a later one - once here, once from the queue - and fire that axiom with
    // a body fact still missing.
    for (int i = begin; i < end; ++i) {
      const GroundAxiom& ax = axioms_[i];
      bool blocked = false;
      for (FactId f : ax.body.neg) blocked = blocked || view.test(f);
      if (blocked) {
        unsatisfied_[i] = -1;  // never fires in this state
        continue;
      }
      int missing = 0;
      for (FactId f : ax.body.pos) missing += view.test(f) ? 0 : 1;
      unsatisfied_[i] = missing;
    }
    for (int i = begin; i < end; ++i) {
      if (unsatisfied_[i] == 0 && !view.test(axioms_[i].head)) {
        set_bit(bits, axioms_[i].head);
        queue_.push_back(axioms_[i].head);
      }
    }
    while (!queue_.empty()) {
      const FactId f = queue_.back();
      queue_.pop_back();
      for (int i : body_consumers_[f]) {
        if (i < begin || i >= end || unsatisfied_[i] <= 0) continue;
        if (--unsatisfied_[i] == 0 && !view.test(axioms_[i].head)) {
          set_bit(bits, axioms_[i].head);
          queue_.push_back(axioms_[i].head);
        }
      }
    }
  }
}

}  // namespace fleetplan::planner
