// Truth of lifted formulas in a state, under a binding of variable slots to objects.
//
// Formulas are evaluated as they are written - and/or/not/imply, quantifiers over
// objects_of_type, equality - without compiling anything away, so the validator shares no
// transformation with the normaliser or grounder it checks.
//
// Quantifiers enumerate objects. A plain nested loop would make `(exists (?q ?m ?n) (and ...))`
// cost |Q|*|M|*|N| lookups, so chains of `exists` over a conjunction (and axiom bodies) check
// each conjunct as soon as the variables it mentions are bound, and prune the rest of the loop.
#pragma once

#include <map>
#include <optional>
#include <unordered_map>
#include <vector>

#include "planner/lifted_task.h"
#include "planner/validate/world_state.h"

namespace fleetplan::planner {

class FormulaEvaluator {
 public:
  explicit FormulaEvaluator(const LiftedTask& task);

  // `binding[slot]` is an object index; every free variable of `f` must be bound. Slots of
  // quantified variables are overwritten.
  bool holds(const Formula& f, std::vector<int>& binding, const AtomSet& state);

  GroundAtom instantiate(const Atom& atom, const std::vector<int>& binding) const;

  // Value of a cost expression; nullopt when a function value is not given in :init, with the
  // missing application in `*missing`.
  std::optional<double> evaluate(const NumericExpression& e, const std::vector<int>& binding,
                                 GroundAtom* missing) const;

  // Calls `visit()` for every assignment to `vars` (written into `binding`) under which every
  // formula of `conjuncts` holds; stops at the first visit that returns true and returns true.
  // `vars` and the conjuncts must outlive the evaluator (they key a cache).
  template <typename Visit>
  bool search(const std::vector<Variable>& vars, const std::vector<const Formula*>& conjuncts,
              std::vector<int>& binding, const AtomSet& state, Visit&& visit);

  // Calls `f(object)` for every object fitting `var`; stops when f returns true.
  template <typename F>
  bool any_object(const Variable& var, F&& f) const;

  // Enough slots for any formula of the task (actions, axioms, goal).
  int max_slots() const { return max_slots_; }

 private:
  // For search(): level 0 holds conjuncts without enumerated variables, level i+1 those whose
  // last enumerated variable is vars[i].
  using Schedule = std::vector<std::vector<const Formula*>>;
  const Schedule& schedule(const std::vector<Variable>& vars,
                           const std::vector<const Formula*>& conjuncts);
  template <typename Visit>
  bool search_from(std::size_t level, const std::vector<Variable>& vars, const Schedule& plan,
                   std::vector<int>& binding, const AtomSet& state, Visit& visit);
  bool holds_exists(const Formula& f, std::vector<int>& binding, const AtomSet& state);

  const LiftedTask& task_;
  FunctionTable values_;
  GroundAtom scratch_;
  int max_slots_ = 0;
  // Keyed by the addresses of the variable list and the first conjunct: both live in the
  // immutable task (or in exists_chains_), so the key is stable.
  std::map<std::pair<const void*, const void*>, Schedule> schedules_;
  std::unordered_map<const Formula*, std::pair<std::vector<Variable>, std::vector<const Formula*>>>
      exists_chains_;
};

// Conjuncts of `f`, with nested `and`s flattened; `f` alone when it is not a conjunction.
void flatten_conjunction(const Formula& f, std::vector<const Formula*>& out);

template <typename F>
bool FormulaEvaluator::any_object(const Variable& var, F&& f) const {
  if (var.types.empty()) {
    for (int o : task_.objects_of_type[0]) {
      if (f(o)) return true;
    }
    return false;
  }
  for (std::size_t i = 0; i < var.types.size(); ++i) {
    for (int o : task_.objects_of_type[var.types[i]]) {
      // Of a union ("either a b"), visit an object only under the first type it fits.
      bool seen = false;
      for (std::size_t j = 0; j < i && !seen; ++j) {
        seen = task_.is_subtype(task_.objects[o].type, var.types[j]);
      }
      if (!seen && f(o)) return true;
    }
  }
  return false;
}

template <typename Visit>
bool FormulaEvaluator::search(const std::vector<Variable>& vars,
                              const std::vector<const Formula*>& conjuncts,
                              std::vector<int>& binding, const AtomSet& state, Visit&& visit) {
  const Schedule& plan = schedule(vars, conjuncts);
  return search_from(0, vars, plan, binding, state, visit);
}

template <typename Visit>
bool FormulaEvaluator::search_from(std::size_t level, const std::vector<Variable>& vars,
                                   const Schedule& plan, std::vector<int>& binding,
                                   const AtomSet& state, Visit& visit) {
  for (const Formula* c : plan[level]) {
    if (!holds(*c, binding, state)) return false;
  }
  if (level == vars.size()) return visit();
  const int slot = vars[level].slot;
  return any_object(vars[level], [&](int o) {
    binding[slot] = o;
    return search_from(level + 1, vars, plan, binding, state, visit);
  });
}

}  // namespace fleetplan::planner
