#include "planner/validate/axiom_evaluator.h"

#include <algorithm>

namespace fleetplan::planner {

namespace {

// Every derived predicate that `f` mentions, with whether the occurrence is negative.
void collect_dependencies(const LiftedTask& task, const Formula& f, bool negative,
                          std::vector<std::pair<int, bool>>& out) {
  using K = Formula::Kind;
  switch (f.kind) {
    case K::kAtom:
      if (task.predicates[f.atom.predicate].is_derived)
        out.emplace_back(f.atom.predicate, negative);
      return;
    case K::kNot:
      collect_dependencies(task, f.children[0], !negative, out);
      return;
    case K::kImply:
      collect_dependencies(task, f.children[0], !negative, out);
      collect_dependencies(task, f.children[1], negative, out);
      return;
    default:
      for (const Formula& c : f.children) collect_dependencies(task, c, negative, out);
  }
}

}  // namespace

std::vector<int> compute_strata(const LiftedTask& task) {
  std::vector<int> stratum(task.predicates.size(), 0);
  std::vector<std::vector<std::pair<int, bool>>> deps(task.axioms.size());
  for (std::size_t a = 0; a < task.axioms.size(); ++a) {
    collect_dependencies(task, task.axioms[a].body, false, deps[a]);
  }
  // Bellman-Ford style relaxation: stratum(head) >= stratum(q), and > for a negative use. A
  // stratum beyond the number of predicates can only come from a cycle through negation.
  const int limit = static_cast<int>(task.predicates.size());
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t a = 0; a < task.axioms.size(); ++a) {
      const int head = task.axioms[a].predicate;
      for (const auto& [q, negative] : deps[a]) {
        const int need = stratum[q] + (negative ? 1 : 0);
        if (stratum[head] >= need) continue;
        stratum[head] = need;
        changed = true;
        if (need > limit) {
          throw SemanticError(task.axioms[a].where,
                              "derived predicate " + task.predicates[head].name +
                                  " depends on itself through negation: the axioms cannot be "
                                  "stratified");
        }
      }
    }
  }
  return stratum;
}

LiftedAxiomEvaluator::LiftedAxiomEvaluator(const LiftedTask& task, FormulaEvaluator& eval)
    : task_(task), eval_(eval), binding_(eval.max_slots(), -1) {
  const std::vector<int> stratum = compute_strata(task);
  conjuncts_.resize(task.axioms.size());
  for (std::size_t a = 0; a < task.axioms.size(); ++a) {
    const int s = stratum[task.axioms[a].predicate];
    if (s >= static_cast<int>(by_stratum_.size())) by_stratum_.resize(s + 1);
    by_stratum_[s].push_back(static_cast<int>(a));
    flatten_conjunction(task.axioms[a].body, conjuncts_[a]);
  }
  // Strata that no axiom fills (possible with gaps) cost nothing; drop them for num_strata().
  by_stratum_.erase(std::remove_if(by_stratum_.begin(), by_stratum_.end(),
                                   [](const auto& v) { return v.empty(); }),
                    by_stratum_.end());
}

void LiftedAxiomEvaluator::extend(AtomSet& state) {
  for (const auto& axioms : by_stratum_) {
    for (bool added = true; added;) {
      added = false;
      for (int a : axioms) {
        const Axiom& axiom = task_.axioms[a];
        eval_.search(axiom.parameters, conjuncts_[a], binding_, state, [&] {
          GroundAtom head{axiom.predicate, {}};
          head.args.reserve(axiom.parameters.size());
          for (const Variable& v : axiom.parameters) head.args.push_back(binding_[v.slot]);
          added |= state.insert(std::move(head)).second;
          return false;  // keep searching: every binding that holds derives an atom
        });
      }
    }
  }
}

}  // namespace fleetplan::planner
