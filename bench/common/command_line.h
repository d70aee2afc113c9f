// The benchmark runners' command-line parsing: --help, and a bad option reported with the
// options' help.
#pragma once

#include <boost/program_options.hpp>
#include <iostream>
#include <string>

namespace fleetplan::bench {

// Parses argv into `vm`. Returns -1 to go on, else the exit code to return at once: 0 after
// printing the help (--help), 2 after a bad command line.
inline int parse_command_line(int argc, char** argv,
                              const boost::program_options::options_description& options,
                              const std::string& program,
                              boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  try {
    po::store(po::parse_command_line(argc, argv, options), vm);
    if (vm.count("help")) {
      std::cout << options << "\n";
      return 0;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << program << ": " << e.what() << "\n" << options << "\n";
    return 2;
  }
  return -1;
}

}  // namespace fleetplan::bench
