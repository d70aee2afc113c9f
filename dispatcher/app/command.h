// The subcommands of the `fleetplan` executable.
//
// A subcommand is one file in this folder defining `int run_<name>(const CommandArgs&)` plus one
// line in the table of main.cc. A command parses its own options (Boost.Program_options), does
// its work through the libraries and returns an exit code; errors propagate as the libraries'
// typed exceptions and main turns them into the documented exit codes.
#pragma once

#include <boost/program_options.hpp>
#include <string>
#include <vector>

namespace fleetplan::app {

struct CommandArgs {
  std::string name;               // e.g. "ground"
  std::vector<std::string> args;  // everything after the subcommand name
};

// Parses `args` against `visible` (named options) and `positional`; handles --help (prints
// `usage` and the options, returns true: the caller returns 0), -v and -q (log levels).
// Throws fleetplan::planner::InputError on a bad command line.
bool parse_command_line(const CommandArgs& cmd, const std::string& usage,
                        boost::program_options::options_description& visible,
                        const boost::program_options::positional_options_description& positional,
                        boost::program_options::variables_map& vm);

// Named options every command shares: --help, --verbose/-v, --quiet/-q.
void add_common_options(boost::program_options::options_description& options);

int run_ground(const CommandArgs& cmd);
int run_plan(const CommandArgs& cmd);
int run_validate(const CommandArgs& cmd);
int run_check(const CommandArgs& cmd);
int run_dispatch(const CommandArgs& cmd);
int run_compare(const CommandArgs& cmd);
int run_serve(const CommandArgs& cmd);
int run_run(const CommandArgs& cmd);
int run_demo(const CommandArgs& cmd);

}  // namespace fleetplan::app
