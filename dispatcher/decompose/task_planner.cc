#include "dispatcher/decompose/task_planner.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cctype>
#include <chrono>
#include <exception>
#include <new>
#include <optional>

#include "dispatcher/decompose/action_graph_builder.h"
#include "dispatcher/decompose/temporal_task_planner.h"
#include "planner/ground/grounder.h"
#include "planner/pddl/front_end.h"
#include "planner/pddl/signature.h"
#include "planner/validate/validator.h"

namespace fleetplan::dispatcher {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The ground plan as the validator reads plans: names, not indices, so that the check runs on
// the lifted semantics independently of the grounder.
planner::Plan as_plan(const planner::LiftedTask& lifted, const planner::GroundTask& ground,
                      const std::vector<planner::OperatorId>& steps) {
  planner::Plan plan;
  for (planner::OperatorId id : steps) {
    const planner::GroundOperator& op = ground.operators.at(id);
    planner::PlanStep step;
    step.action = lifted.actions.at(op.action).name;
    for (int object : op.args) step.args.push_back(lifted.objects.at(object).name);
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

void solve(const TaskPlanRequest& request, const DecomposeMapping& mapping, PlannedTask& out) {
  const planner::pddl::FrontEndOptions fe_options;
  std::vector<planner::Diagnostic> warnings;
  const std::string problem_text = request.problem_text.empty()
                                       ? planner::read_text_file(request.problem_file)
                                       : request.problem_text;
  const std::string problem_name = request.problem_file.empty()
                                       ? "task " + request.task_id + " (problem)"
                                       : request.problem_file;
  // The domain parsed once for the scenario, or here (a request of its own).
  std::shared_ptr<const planner::pddl::ast::Domain> domain = request.domain;
  if (!domain) {
    domain = std::make_shared<const planner::pddl::ast::Domain>(planner::pddl::parse_domain(
        request.domain_text.empty() ? planner::read_text_file(request.domain_file)
                                    : request.domain_text,
        request.domain_file));
  }
  const planner::pddl::ast::Problem problem = planner::pddl::parse_problem(problem_text, problem_name);
  if (planner::pddl::is_temporal(*domain)) {
    plan_temporal_task(request, mapping, *domain, problem, out);
    return;
  }
  const std::optional<planner::LiftedTask> built =
      planner::pddl::build_task(*domain, problem, fe_options, &warnings);
  const planner::LiftedTask& lifted = *built;
  for (const auto& w : warnings) spdlog::warn("task {}: {}", request.task_id, w.format());
  const planner::GroundTask ground = planner::ground(lifted);
  out.facts = ground.num_facts();
  out.operators = ground.num_operators();

  planner::PlannerOptions options = request.planner;
  options.on_plan = nullptr;
  const planner::PlannerResult result = planner::run_planner(ground, options);
  out.search_seconds = result.statistics.seconds;

  const planner::ValidationReport report =
      planner::validate_plan(lifted, as_plan(lifted, ground, result.plan));
  if (!report.valid) {
    out.failure = PlanFailure::kInternal;
    out.error = "the planner's plan does not validate: " + report.format(lifted);
    return;
  }
  for (planner::OperatorId id : result.plan) out.plan.push_back(ground.operators.at(id).name);
  GraphBuildOptions graph_options;
  graph_options.durations = request.durations;
  out.graph = build_action_graph(lifted, ground, result.plan, mapping, graph_options);
  out.ok = true;
}

}  // namespace

PlannedTask plan_task(const TaskPlanRequest& request, const DecomposeMapping& mapping) {
  PlannedTask out;
  out.task_id = request.task_id;
  const auto t0 = Clock::now();
  const auto fail = [&](PlanFailure failure, const std::string& message) {
    out = PlannedTask{};
    out.task_id = request.task_id;
    out.failure = failure;
    out.error = message;
  };
  try {
    solve(request, mapping, out);
  } catch (const planner::InputError& e) {
    fail(PlanFailure::kInputError, e.what());
  } catch (const planner::Unsolvable& e) {
    fail(PlanFailure::kUnsolvable, e.what());
  } catch (const planner::LimitReached& e) {
    fail(PlanFailure::kLimit, e.what());
  } catch (const std::bad_alloc&) {
    fail(PlanFailure::kLimit, "out of memory");
  } catch (const std::exception& e) {
    fail(PlanFailure::kInternal, e.what());
  }
  out.planning_seconds = seconds_since(t0);
  if (out.ok) {
    spdlog::debug("task {}: planned {} step(s), {} ordering edge(s) in {:.3f}s", out.task_id,
                  out.plan.size(), out.graph.edges.size(), out.planning_seconds);
  } else {
    spdlog::warn("task {}: not planned ({}): {}", out.task_id, to_string(out.failure), out.error);
  }
  return out;
}

}  // namespace fleetplan::dispatcher
