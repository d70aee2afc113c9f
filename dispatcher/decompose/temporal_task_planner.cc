#include "dispatcher/decompose/temporal_task_planner.h"

#include <spdlog/spdlog.h>

#include "dispatcher/decompose/temporal_graph_builder.h"
#include "planner/pddl/front_end.h"
#include "planner/temporal/temporal_search.h"
#include "planner/temporal/temporal_task.h"
#include "planner/temporal/temporal_validator.h"

namespace fleetplan::dispatcher {

namespace temporal = planner::temporal;

void plan_temporal_task(const TaskPlanRequest& request, const DecomposeMapping& mapping,
                        const planner::pddl::ast::Domain& domain,
                        const planner::pddl::ast::Problem& problem, PlannedTask& out) {
  std::vector<planner::Diagnostic> warnings;
  const temporal::LiftedTemporalTask lifted =
      temporal::build_temporal_task(domain, problem, &warnings);
  for (const auto& w : warnings) spdlog::warn("task {}: {}", request.task_id, w.format());
  const temporal::GroundTemporalTask ground = temporal::ground_temporal(lifted);
  out.facts = ground.task.num_facts();
  out.operators = ground.task.num_operators();

  temporal::TemporalSearchOptions options;
  options.time_limit_seconds = request.planner.time_limit_s;
  temporal::TemporalSearchStatistics statistics;
  const temporal::TemporalPlan plan = temporal::solve_temporal(ground, options, &statistics);
  out.search_seconds = statistics.seconds;

  // The independent check, on the lifted task and the plan as it prints.
  const temporal::TemporalValidationReport report = temporal::validate_temporal_plan(
      lifted, temporal::read_temporal_plan(temporal::format_temporal_plan(plan),
                                   "task " + request.task_id + " (plan)"));
  if (!report.valid) {
    out.failure = PlanFailure::kInternal;
    out.error = "the temporal planner's plan does not validate: " + report.format();
    return;
  }
  for (const temporal::TemporalStep& step : plan.steps) out.plan.push_back(step.to_string());
  GraphBuildOptions graph_options;
  graph_options.durations = request.durations;
  out.graph = build_temporal_action_graph(lifted, ground, plan, mapping, graph_options);
  out.ok = true;
}

}  // namespace fleetplan::dispatcher
