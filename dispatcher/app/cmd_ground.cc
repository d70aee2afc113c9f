// fleetplan ground DOMAIN PROBLEM: parse, normalise and ground; print sizes and phase times.
#include <fmt/format.h>

#include <chrono>
#include <iostream>

#include "dispatcher/app/command.h"
#include "planner/ground/grounder.h"
#include "planner/pddl/front_end.h"

namespace po = boost::program_options;

namespace fleetplan::app {

int run_ground(const CommandArgs& cmd) {
  po::options_description options("options");
  add_common_options(options);
  std::string domain_file, problem_file;
  options.add_options()("domain", po::value(&domain_file)->required(), "domain file")(
      "problem", po::value(&problem_file)->required(), "problem file")(
      "strict", "treat every warning as an error");
  po::positional_options_description positional;
  positional.add("domain", 1).add("problem", 1);
  po::variables_map vm;
  if (parse_command_line(cmd, "DOMAIN PROBLEM [--strict]", options, positional, vm)) return 0;

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  planner::pddl::FrontEndOptions fe_options;
  fe_options.strict = vm.count("strict") > 0;
  std::vector<planner::Diagnostic> warnings;
  const planner::LiftedTask lifted =
      planner::pddl::load_task(domain_file, problem_file, fe_options, &warnings);
  for (const auto& w : warnings) std::cerr << w.format() << "\n";
  const auto t1 = Clock::now();
  planner::GroundStatistics stats;
  const planner::GroundTask task = planner::ground(lifted, &stats);
  const double parse_s = std::chrono::duration<double>(t1 - t0).count();

  int derived = 0;
  for (const auto& f : task.facts) derived += f.is_derived ? 1 : 0;
  const double total = parse_s + stats.normalize_seconds + stats.ground_seconds;
  auto row = [](const std::string& label, const std::string& value) {
    std::cout << label << std::string(16 - label.size(), ' ') << value << "\n";
  };
  row("domain", lifted.domain_name);
  row("problem", lifted.problem_name);
  row("facts", std::to_string(task.num_facts()) + " (" + std::to_string(derived) + " derived)");
  row("operators", std::to_string(task.num_operators()));
  row("constant facts", fmt::format("{} removed ({} operators needing one false)",
                                    stats.facts_constant, stats.operators_dropped_constant));
  row("axioms", std::to_string(task.axioms.size()) + " in " +
                    std::to_string(task.num_axiom_layers) + " layers");
  row("goal facts", std::to_string(task.goal.pos.size() + task.goal.neg.size()));
  row("action costs", task.has_action_costs ? "yes" : "no (unit cost)");
  auto seconds = [](double s) { return fmt::format("{:.4f} s", s); };
  row("time parse", seconds(parse_s));
  row("time normalise", seconds(stats.normalize_seconds));
  row("time ground", seconds(stats.ground_seconds));
  row("time total", seconds(total));
  return 0;
}

}  // namespace fleetplan::app
