#include "dispatcher/app/command.h"

#include <spdlog/spdlog.h>

#include <iostream>

#include "planner/errors.h"

namespace po = boost::program_options;

namespace fleetplan::app {

void add_common_options(po::options_description& options) {
  options.add_options()("help,h", "show this help and exit")(
      "verbose,v", "log more (debug level) on stderr")("quiet,q", "log only errors on stderr");
}

bool parse_command_line(const CommandArgs& cmd, const std::string& usage,
                        po::options_description& visible,
                        const po::positional_options_description& positional,
                        po::variables_map& vm) {
  try {
    po::store(po::command_line_parser(cmd.args).options(visible).positional(positional).run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: fleetplan " << cmd.name << " " << usage << "\n\n" << visible << "\n";
      return true;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw planner::InputError({}, "fleetplan " + cmd.name + ": " + e.what() +
                                      " (see 'fleetplan " + cmd.name + " --help')");
  }
  if (vm.count("verbose")) spdlog::set_level(spdlog::level::debug);
  if (vm.count("quiet")) spdlog::set_level(spdlog::level::err);
  return false;
}

}  // namespace fleetplan::app
