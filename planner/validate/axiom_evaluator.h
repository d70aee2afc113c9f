// Derived predicates: the atoms that the :derived axioms make true in a state.
//
// Axioms are stratified: a derived predicate that uses another one under negation (`not`, or the
// antecedent of `imply`) sits in a higher stratum. Strata are evaluated in order, each to a
// fixpoint, with negation as failure on the completed lower strata - the semantics of
// PDDL 2.2 and of Fast Downward. A task whose axioms cannot be stratified is refused.
//
// Evaluation is naive (every round re-derives everything): simple to trust, and fast enough for
// the validator since each axiom body is searched with conjunct pruning.
#pragma once

#include <vector>

#include "planner/lifted_task.h"
#include "planner/validate/formula_evaluator.h"

namespace fleetplan::planner {

// Stratum of every predicate (0 for basic ones). Throws SemanticError, at the offending axiom,
// when a derived predicate depends negatively on itself through any chain.
std::vector<int> compute_strata(const LiftedTask& task);

class LiftedAxiomEvaluator {
 public:
  LiftedAxiomEvaluator(const LiftedTask& task, FormulaEvaluator& eval);

  // Adds every derived atom that holds in `state` (which must hold no derived atoms yet).
  void extend(AtomSet& state);

  int num_strata() const { return static_cast<int>(by_stratum_.size()); }

 private:
  const LiftedTask& task_;
  FormulaEvaluator& eval_;
  std::vector<std::vector<int>> by_stratum_;            // axiom indices
  std::vector<std::vector<const Formula*>> conjuncts_;  // per axiom
  std::vector<int> binding_;
};

// The state as formulas see it: basic atoms plus, when the task has axioms, the derived ones
// (recomputed on each call; without axioms the basic state itself). For the validators.
class AxiomStateView {
 public:
  AxiomStateView(const LiftedTask& task, FormulaEvaluator& eval)
      : has_axioms_(!task.axioms.empty()), axioms_(task, eval) {}
  const AtomSet& of(const AtomSet& basic) {
    if (!has_axioms_) return basic;
    full_ = basic;
    axioms_.extend(full_);
    return full_;
  }

 private:
  bool has_axioms_;
  LiftedAxiomEvaluator axioms_;
  AtomSet full_;
};

}  // namespace fleetplan::planner
