// Temporal plan -> action graph: every step of a validated temporal plan becomes one dispatcher
// Action with the plan's duration, and the plan's causal and threat orderings between happenings
// become the graph's orderings (docs/temporal.md, "The action graph").
//
// Orderings: two happenings (starts and ends of steps; an instantaneous step is both) of
// different steps interfere when one changes a fact that the other reads or changes; an
// over-all condition counts as read at the action's start and at its end. Each interfering pair
// keeps its plan order - the precedences POPF's STN holds between happenings. A precedence
// between X and Y becomes the finish-start edge X -> Y when the plan has X end before Y starts
// (the edge is stronger than the precedence, and the plan's own schedule satisfies it); any
// schedule that keeps every edge keeps every such precedence, hence the plan's states and its
// validity. A precedence between steps the plan overlaps (required concurrency: Y must start
// while X runs) cannot be a finish-start edge; it goes to ActionGraph::timed_orderings.
// Orderings with timed initial literals are not in the graph: a literal is no action.
//
// Duration of an action: the task's own duration for the schema, else the mapping's, else the
// plan's (the scenario overrides only where it says so). Location and actor as in
// action_graph_builder.h; a step with no location parameter (localise ?v) takes the location of
// its actor's previous step in the plan (else its next one).
//
// Robots: a step's first argument of a robot type is its actor (Action::actor; steps with the
// same actor form a binding group); its other robot arguments are robots that must be present
// while it runs (Action::present - IROS wait_load_at_machine ?r ?h ?m: ?h), which the dispatcher
// holds at the step's location (sim/simulator.h).
#pragma once

#include "dispatcher/decompose/action_graph_builder.h"
#include "planner/temporal/temporal_plan.h"
#include "planner/temporal/temporal_task.h"

namespace fleetplan::dispatcher {

// `plan` is a plan of `ground`, grounded from `lifted`. Throws DecomposeError.
ActionGraph build_temporal_action_graph(const planner::temporal::LiftedTemporalTask& lifted,
                                        const planner::temporal::GroundTemporalTask& ground,
                                        const planner::temporal::TemporalPlan& plan,
                                        const DecomposeMapping& mapping,
                                        const GraphBuildOptions& options = {});

}  // namespace fleetplan::dispatcher
