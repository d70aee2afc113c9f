// solve_temporal: forward search over snap actions with an STN at every state (POPF / OPTIC).
//
// A search state is the set of true facts (the `running-*` bookkeeping facts say which
// durative actions are open), the index of the next timed initial literal, and the sequence of
// happenings that led to it as an STN: consecutive happenings are at least epsilon apart, each
// end lies within its action's duration bounds after its start, every happening before an open
// action's end lies within that action's maximum duration, and every happening before a timed
// literal lies epsilon before its time. Successors: start a durative action, end an open one,
// apply an instantaneous action, or let the next timed literal happen - each kept only if the
// over-all invariants of the open actions still hold and the STN stays consistent. Because ends
// are separate choices, actions can be made to overlap: required concurrency is solved.
//
// As POPF: enforced hill climbing on h^FF of the snap-action relaxation (planner/heuristics)
// with its helpful actions, and when that gets stuck, greedy best-first search from the start
// with a second queue for helpful successors. Two relaxations: the plain one (a start snap needs
// its at-start condition only) for a first, bounded hill climbing, then the one where a start
// also needs the action's over-all condition (POPF's relaxed planning graph) for a second hill
// climbing and the best-first search. Duplicate states (same facts and timed-literal
// index) are pruned, as POPF does, which costs completeness only where timing alone differs.
// The plan's times are the STN's earliest times, its makespan their maximum.
#pragma once

#include <cstddef>

#include "planner/temporal/temporal_plan.h"
#include "planner/temporal/temporal_task.h"

namespace fleetplan::planner::temporal {

struct TemporalSearchOptions {
  double epsilon = 0.001;                  // separation of successive happenings, as OPTIC
  std::size_t max_expansions = 2'000'000;  // LimitReached beyond
  double time_limit_seconds = 0;           // 0: none
  // Enforced hill climbing on helpful actions first (as POPF); best-first search if it fails.
  bool hill_climbing = true;
  // Hill climbing first runs on the plain snap relaxation and gives up after this many
  // expansions, then restarts on the relaxation with the over-all conditions at the starts.
  // Where the plain one leads to a plan it does so at once (floor-tile, IROS: a few hundred);
  // where it does not (turn-and-open) it can wander for tens of thousands.
  std::size_t plain_climb_expansions = 5000;
  // After the first plan: best-first searches for a shorter makespan, pruning by the best one
  // found, until this many expansions in all (0: keep the first plan).
  std::size_t improvement_expansions = 1000;
};

struct TemporalSearchStatistics {
  std::size_t expanded = 0, generated = 0, duplicates = 0, inconsistent = 0, dead_ends = 0;
  int initial_h = 0;
  int improvements = 0;  // plans found after the first, each with a shorter makespan
  double makespan = 0;
  double seconds = 0;
};

// Throws Unsolvable when the search space is exhausted, LimitReached on a budget.
TemporalPlan solve_temporal(const GroundTemporalTask& task,
                            const TemporalSearchOptions& options = {},
                            TemporalSearchStatistics* statistics = nullptr);

}  // namespace fleetplan::planner::temporal
