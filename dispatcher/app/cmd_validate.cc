// fleetplan validate DOMAIN PROBLEM PLAN: execute the plan on the lifted semantics; with
// --reschedule, print a valid sequential plan's minimal-makespan schedule (reschedule_files.h).
#include <iostream>

#include "dispatcher/app/command.h"
#include "planner/ground/grounder.h"
#include "planner/pddl/front_end.h"
#include "planner/temporal/reschedule_files.h"
#include "planner/temporal/temporal_files.h"
#include "planner/validate/plan_reader.h"
#include "planner/validate/validator.h"

namespace po = boost::program_options;

namespace fleetplan::app {

int run_validate(const CommandArgs& cmd) {
  po::options_description options("options");
  add_common_options(options);
  std::string domain_file, problem_file, plan_file, durations_file;
  double separation = 0.001;
  options.add_options()("domain", po::value(&domain_file)->required(), "domain file")(
      "problem", po::value(&problem_file)->required(), "problem file")(
      "plan", po::value(&plan_file)->required(), "plan file (IPC format, classical or temporal)")(
      "strict", "treat every warning as an error")(
      "reschedule",
      "a valid sequential plan: also print its minimal-makespan partial-order schedule")(
      "durations", po::value(&durations_file),
      "with --reschedule: YAML map schema -> duration (key `default`; else 1)")(
      "separation", po::value(&separation)->default_value(separation),
      "with --reschedule: time between dependent steps");
  po::positional_options_description positional;
  positional.add("domain", 1).add("problem", 1).add("plan", 1);
  po::variables_map vm;
  if (parse_command_line(cmd,
                         "DOMAIN PROBLEM PLAN [--strict] [--reschedule [--durations F] "
                         "[--separation S]]",
                         options, positional, vm)) {
    return 0;
  }
  const bool reschedule = vm.count("reschedule") > 0;
  if (!reschedule && (vm.count("durations") > 0 || !vm["separation"].defaulted())) {
    throw planner::InputError({},
                              "fleetplan validate: --durations and --separation need "
                              "--reschedule");
  }

  if (planner::temporal::is_temporal_domain(domain_file)) {
    if (reschedule) {
      throw planner::InputError({},
                                "fleetplan validate --reschedule: the plan of a temporal "
                                "domain is already scheduled; give a classical plan");
    }
    // Durative actions: PDDL 2.1 happenings, invariants, durations and epsilon separation.
    std::vector<planner::Diagnostic> warnings;
    const auto report = planner::temporal::validate_temporal_files(
        domain_file, problem_file, plan_file, vm.count("strict") > 0, &warnings);
    for (const auto& w : warnings) std::cerr << w.format() << "\n";
    std::cout << report.format() << "\n";
    return report.valid ? 0 : static_cast<int>(planner::ExitCode::kInvalidPlan);
  }
  planner::pddl::FrontEndOptions fe_options;
  fe_options.strict = vm.count("strict") > 0;
  std::vector<planner::Diagnostic> warnings;
  const planner::LiftedTask task =
      planner::pddl::load_task(domain_file, problem_file, fe_options, &warnings);
  for (const auto& w : warnings) std::cerr << w.format() << "\n";
  const planner::Plan plan = planner::read_plan_file(plan_file);
  const planner::ValidationReport report = planner::validate_plan(task, plan);
  std::cout << report.format(task) << "\n";
  if (!report.valid) return static_cast<int>(planner::ExitCode::kInvalidPlan);
  if (reschedule) {
    // Without relevance pruning: a valid plan may contain a step that does not serve the goal.
    const planner::GroundTask ground =
        planner::ground(task, nullptr, planner::GroundOptions{.remove_irrelevant = false});
    std::vector<std::string> steps;
    for (const auto& step : plan.steps) steps.push_back(step.to_string());
    const auto durations = durations_file.empty()
                               ? planner::temporal::StepDurations{}
                               : planner::temporal::read_step_durations(durations_file, task);
    const auto result = planner::temporal::reschedule_plan(
        task, ground, planner::temporal::operators_of(ground, steps), durations,
        {.separation = separation});
    std::cout << planner::temporal::format_schedule(result);
  }
  return 0;
}

}  // namespace fleetplan::app
