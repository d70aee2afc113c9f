// fleetplan: plan and dispatch work for a fleet of heterogeneous robots.
//
// The only place where exceptions become exit codes (README, "Exit codes").
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "dispatcher/app/command.h"
#include "planner/errors.h"

namespace {

using fleetplan::planner::ExitCode;

struct CommandEntry {
  const char* name;
  const char* summary;
  int (*run)(const fleetplan::app::CommandArgs&);
};

// One line per subcommand.
constexpr CommandEntry kCommands[] = {
    {"ground", "parse and ground DOMAIN PROBLEM, print sizes and phase times",
     fleetplan::app::run_ground},
    {"plan", "find a plan for DOMAIN PROBLEM (IPC format on stdout)", fleetplan::app::run_plan},
    {"validate", "check a plan for DOMAIN PROBLEM on the lifted semantics",
     fleetplan::app::run_validate},
    {"check", "compare the grounded task with the lifted semantics, state by state",
     fleetplan::app::run_check},
    {"dispatch", "simulate SCENARIO under one allocation policy, report metrics",
     fleetplan::app::run_dispatch},
    {"compare", "run every allocation policy on SCENARIO, side by side",
     fleetplan::app::run_compare},
    {"serve", "live dispatch: events as JSON lines on stdin, commands on stdout",
     fleetplan::app::run_serve},
    {"run", "plan SCENARIO's PDDL tasks, then dispatch them (every policy, or --policy)",
     fleetplan::app::run_run},
    {"demo", "the paper's experiments planned from PDDL and dispatched, no arguments",
     fleetplan::app::run_demo},
};

void print_usage(std::ostream& out) {
  out << "usage: fleetplan COMMAND [OPTIONS] [ARGS]\n\ncommands:\n";
  for (const auto& c : kCommands) {
    out << "  " << c.name << std::string(12 - std::strlen(c.name), ' ') << c.summary << "\n";
  }
  out << "\n'fleetplan COMMAND --help' describes a command.\n"
         "exit codes: 0 success, 1 invalid plan (validate) or a difference (check),\n"
         "            2 input error, 3 unsolvable, 4 time or memory limit reached,\n"
         "            5 internal error\n";
}

int code(ExitCode c) { return static_cast<int>(c); }

}  // namespace

int main(int argc, char** argv) {
  auto logger = spdlog::stderr_color_mt("fleetplan");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%T.%e] [%^%l%$] %v");

  if (argc < 2) {
    print_usage(std::cerr);
    return code(ExitCode::kInputError);
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(std::cout);
    return code(ExitCode::kSuccess);
  }
  for (const auto& c : kCommands) {
    if (name != c.name) continue;
    fleetplan::app::CommandArgs cmd{name, {argv + 2, argv + argc}};
    try {
      return c.run(cmd);
    } catch (const fleetplan::planner::InputError& e) {
      std::cerr << e.what() << "\n";
      return code(ExitCode::kInputError);
    } catch (const fleetplan::planner::Unsolvable& e) {
      std::cerr << "unsolvable: " << e.what() << "\n";
      return code(ExitCode::kUnsolvable);
    } catch (const fleetplan::planner::LimitReached& e) {
      std::cerr << "limit reached: " << e.what() << "\n";
      return code(ExitCode::kLimitReached);
    } catch (const std::bad_alloc&) {
      std::cerr << "limit reached: out of memory\n";
      return code(ExitCode::kLimitReached);
    } catch (const std::exception& e) {
      std::cerr << "internal error: " << e.what() << "\n";
      return code(ExitCode::kInternalError);
    }
  }
  std::cerr << "fleetplan: unknown command '" << name << "'\n\n";
  print_usage(std::cerr);
  return code(ExitCode::kInputError);
}
