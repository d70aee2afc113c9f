// fleetplan validate DOMAIN PROBLEM PLAN: execute the plan on the lifted semantics.
#include <iostream>

#include "dispatcher/app/command.h"
#include "planner/pddl/front_end.h"
#include "planner/temporal/temporal_files.h"
#include "planner/validate/plan_reader.h"
#include "planner/validate/validator.h"

namespace po = boost::program_options;

namespace fleetplan::app {

int run_validate(const CommandArgs& cmd) {
  po::options_description options("options");
  add_common_options(options);
  std::string domain_file, problem_file, plan_file;
  options.add_options()("domain", po::value(&domain_file)->required(), "domain file")(
      "problem", po::value(&problem_file)->required(), "problem file")(
      "plan", po::value(&plan_file)->required(), "plan file (IPC format, classical or temporal)")(
      "strict", "treat every warning as an error");
  po::positional_options_description positional;
  positional.add("domain", 1).add("problem", 1).add("plan", 1);
  po::variables_map vm;
  if (parse_command_line(cmd, "DOMAIN PROBLEM PLAN [--strict]", options, positional, vm)) return 0;

  if (planner::temporal::is_temporal_domain(domain_file)) {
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
  return report.valid ? 0 : static_cast<int>(planner::ExitCode::kInvalidPlan);
}

}  // namespace fleetplan::app
