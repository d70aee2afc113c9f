// fleetplan demo: the README's main job on the bundled files, with no arguments - the paper's
// experiment 2 planned from PDDL (problems/e2e/paper-exp2-pddl.yaml) and dispatched under every
// policy (auction, auction-paper, greedy, optimal-round), the comparison printed and the Gantt
// charts written to ./fleetplan-demo.svg; then the paper's experiment 1 (the factory) the same way
// (./fleetplan-demo-exp1.svg).
//
// The bundled files are found, first match wins, in: $FLEETPLAN_DATA_DIR; beside the executable
// (<exe>/.., <exe>/../.., <exe>/../share/fleetplan - so build/bin/fleetplan of a fresh clone
// finds the clone); the source tree the executable was built from (FLEETPLAN_SOURCE_DIR).
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "dispatcher/app/command.h"
#include "planner/errors.h"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace fleetplan::app {

namespace {

constexpr const char* kMarker = "problems/e2e/paper-exp2-pddl.yaml";

std::vector<fs::path> data_dir_candidates() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("FLEETPLAN_DATA_DIR"); env != nullptr && *env != '\0') {
    candidates.emplace_back(env);
  }
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path bin = exe.parent_path();
    candidates.push_back(bin.parent_path());
    candidates.push_back(bin.parent_path().parent_path());
    candidates.push_back(bin.parent_path() / "share" / "fleetplan");
  }
#ifdef FLEETPLAN_SOURCE_DIR
  candidates.emplace_back(FLEETPLAN_SOURCE_DIR);
#endif
  return candidates;
}

fs::path find_data_dir() {
  const auto candidates = data_dir_candidates();
  std::string tried;
  for (const fs::path& dir : candidates) {
    std::error_code error;
    if (fs::is_regular_file(dir / kMarker, error)) return dir;
    tried += "\n  " + (dir / kMarker).string();
  }
  throw planner::FileError({}, "fleetplan demo: the bundled scenarios are not found; tried:" +
                                   tried + "\n(set FLEETPLAN_DATA_DIR to the source tree)");
}

}  // namespace

int run_demo(const CommandArgs& cmd) {
  po::options_description options("options");
  add_common_options(options);
  std::string output_dir = ".";
  int threads = -1;
  options.add_options()("output-dir", po::value(&output_dir)->default_value(output_dir),
                        "where the Gantt SVG files go")(
      "threads", po::value(&threads), "plan this many tasks at once (default: one per core)");
  po::positional_options_description positional;
  po::variables_map vm;
  if (parse_command_line(cmd, "[--output-dir D] [--threads N]", options, positional, vm)) return 0;

  const fs::path data = find_data_dir();
  fs::create_directories(output_dir);
  struct Part {
    const char* title;
    const char* scenario;
    const char* svg;
  };
  const Part parts[] = {
      {"The paper's experiment 2 (table 2), each task planned from PDDL",
       "problems/e2e/paper-exp2-pddl.yaml", "fleetplan-demo.svg"},
      {"The paper's experiment 1 (the factory), planned from PDDL",
       "problems/e2e/paper-exp1-pddl.yaml", "fleetplan-demo-exp1.svg"},
  };
  for (const Part& part : parts) {
    const std::string scenario = (data / part.scenario).string();
    const std::string svg = (fs::path(output_dir) / part.svg).string();
    std::cout << "=== " << part.title << "\n    " << scenario << "\n\n" << std::flush;
    CommandArgs run{"run", {scenario, "--gantt", svg}};
    if (threads >= 0) run.args.insert(run.args.end(), {"--threads", std::to_string(threads)});
    if (vm.count("verbose")) run.args.push_back("--verbose");
    if (vm.count("quiet")) run.args.push_back("--quiet");
    if (const int code = run_run(run); code != 0) return code;
    std::cout << "\nGantt charts (auction, auction-paper, greedy, optimal-round): "
              << fs::absolute(svg).lexically_normal().string() << "\n\n";
  }
  return 0;
}

}  // namespace fleetplan::app
