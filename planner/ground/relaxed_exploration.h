// Relaxed reachability: the atoms, action instances and axiom instances reachable when delete
// effects (and negative conditions on what can change) are ignored.
//
// As in Fast Downward's translator (pddl_to_prolog + build_model), the task becomes a Datalog
// program evaluated bottom-up:
//   action@i(params)   :- positive preconditions            (one rule per normalised action)
//   atom(args)         :- action@i(params), effect condition (one rule per add effect)
//   axiom@j(vars)      :- positive body                     (one rule per normalised axiom)
//   head(args)         :- axiom@j(vars)
// Types are unary static relations (variable domains), equalities and negated static atoms are
// filters. Evaluation is semi-naive: an atom taken from the queue is published and joined with
// the published atoms of every rule body it occurs in, so each rule instance is found when its
// last body atom arrives. Static atoms are all published first, so they never trigger a rule
// that also needs a changing atom.
#pragma once

#include <cstddef>
#include <vector>

#include "planner/ground/atom_model.h"
#include "planner/ground/join.h"
#include "planner/lifted_task.h"
#include "planner/normalize/normalized_task.h"

namespace fleetplan::planner {

struct ExplorationResult {
  AtomModel model;                    // predicates [0, task.predicates.size()) are the task's
  std::vector<int> action_instances;  // per NormalAction: the model predicate of its instances
  std::vector<int> axiom_instances;   // per NormalAxiom
  std::size_t num_rules = 0;
  std::size_t queue_pushes = 0;
};

ExplorationResult explore(const LiftedTask& lifted, const NormalizedTask& task,
                          TypeDomains& domains);

// The query for a conjunction of literals, with `variables` typing its slots: positive atoms
// must be in the model, equalities and negated static atoms are filters, negated changing
// atoms are left out (relaxed). Slots are typed by `variables`; a slot used but not listed
// ranges over every object.
JoinQuery condition_query(const NormalizedTask& task, const std::vector<Literal>& literals,
                          const std::vector<Variable>& variables, int num_slots,
                          TypeDomains& domains);

}  // namespace fleetplan::planner
