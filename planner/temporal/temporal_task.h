// The temporal task: PDDL 2.1 durative actions compiled into snap actions, ground.
//
// Design (the route of POPF / OPTIC and Temporal Fast Downward):
// - Each durative action `a` becomes two classical schemas of the LiftedTask, `a-start` and
//   `a-end`, with the parameters of `a`. `a-start` has the at-start conditions and effects and
//   adds the bookkeeping atom `(running-a ?params)`; `a-end` needs `running-a`, the over-all and
//   the at-end conditions and has the at-end effects, deleting `running-a`. Over-all conditions
//   sit in the end's precondition so that the classical grounder prunes instances whose
//   invariant is statically false; the invariant is also kept apart (GroundDurativeAction::
//   invariant) for the checks inside the interval.
// - Timed initial literals become one parameterless schema each, so the grounder sees their
//   atoms change and does not evaluate them away as static; those operators are never applied
//   by search or validation, only replayed at their times.
// - Durations are expressions over static functions (`(distance ?from ?to)`), evaluated per
//   ground action from :init. An instance whose duration is undefined (no :init value) cannot
//   be executed, as in VAL, and is left out.
// - Classical `:action`s stay instantaneous actions.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "planner/ground_task.h"
#include "planner/lifted_task.h"

namespace fleetplan::planner::pddl::ast {
struct Domain;
struct Problem;
}  // namespace fleetplan::planner::pddl::ast

namespace fleetplan::planner::temporal {

// A durative-action schema beside its two snap schemas in the compiled LiftedTask.
struct DurativeSchema {
  std::string name;
  int start_action = -1;  // index into LiftedTask::actions
  int end_action = -1;
  // Bounds on ?duration; absent means unbounded (lower bound 0).
  std::optional<NumericExpression> min_duration;
  std::optional<NumericExpression> max_duration;
  Formula over_all;  // over the schema's parameter slots
};

struct LiftedTimedLiteral {
  double time = 0;
  GroundAtom atom;
  bool negated = false;
  int action = -1;  // the parameterless schema that makes the atom fluent for the grounder
};

struct LiftedTemporalTask {
  LiftedTask task;  // snap-compiled: classical actions, snap schemas, TIL schemas
  std::vector<DurativeSchema> durative;
  std::vector<LiftedTimedLiteral> timed_literals;
  // Per action of `task`: what it is.
  enum class Role : std::uint8_t { kInstant, kStart, kEnd, kTimedLiteral };
  std::vector<Role> role;
  std::vector<int> schema_of_action;  // durative index for kStart/kEnd, else -1
};

// Builds the temporal task from parsed files; SemanticError / UnsupportedFeature with position
// for what it cannot handle (numeric fluents that change, continuous effects, ...).
LiftedTemporalTask build_temporal_task(const pddl::ast::Domain& domain,
                                       const pddl::ast::Problem& problem,
                                       std::vector<Diagnostic>* warnings = nullptr);
LiftedTemporalTask load_temporal_task(const std::string& domain_file,
                                      const std::string& problem_file,
                                      std::vector<Diagnostic>* warnings = nullptr);

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

struct GroundDurativeAction {
  std::string name;  // "(goto_waypoint kenny wp0 wp1)"
  OperatorId start = -1;
  OperatorId end = -1;
  double min_duration = 0;
  double max_duration = kUnbounded;
  Condition invariant;  // fluent facts of the over-all condition
  FactId running = -1;  // the bookkeeping fact
  // Facts the end snap reads (conditions) and writes (effects), sorted: a happening that
  // touches them while the action is open must come before its end.
  std::vector<FactId> end_reads, end_writes;
};

struct GroundTimedLiteral {
  double time = 0;
  FactId fact = -1;
  bool is_add = true;
};

struct GroundTemporalTask {
  GroundTask task;
  std::vector<GroundDurativeAction> actions;
  std::vector<GroundTimedLiteral> timed_literals;  // sorted by time
  enum class Kind : std::uint8_t { kInstant, kStart, kEnd, kTimedLiteral, kUnusable };
  std::vector<Kind> kind;           // per operator
  std::vector<int> durative_of;     // per operator: index into actions, or -1
  std::vector<OperatorId> instant;  // operators of classical actions
  bool minimize_total_time = false;

  // Index of the durative action or instantaneous operator a plan step names, by its PDDL
  // spelling; -1 when unknown.
  int find_durative(const std::string& name) const;
  OperatorId find_instant(const std::string& name) const;
};

struct TemporalGroundOptions {
  // Pass-through to the classical grounder's relevance pruning. The validator turns it off so
  // that an irrelevant but applicable step is still checked, not reported unknown.
  bool remove_irrelevant = true;
};

GroundTemporalTask ground_temporal(const LiftedTemporalTask& lifted,
                                   const TemporalGroundOptions& options = {});

}  // namespace fleetplan::planner::temporal
