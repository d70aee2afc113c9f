#include "tests/fuzz/fuzz_support.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "planner/pddl/front_end.h"

namespace fleetplan::fuzz {

namespace fs = std::filesystem;

namespace {

fs::path source_dir() {
  // FLEETPLAN_FUZZ_SOURCE_DIR lets a fuzzer binary run from another checkout.
  if (const char* dir = std::getenv("FLEETPLAN_FUZZ_SOURCE_DIR")) return dir;
  return FLEETPLAN_SOURCE_DIR;
}

std::vector<fs::path> sorted_files(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == extension) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// A harness without its data would fuzz nothing useful: say so and stop.
[[noreturn]] void missing_data(const fs::path& dir) {
  std::fprintf(stderr, "fuzz: no bundled PDDL under %s (set FLEETPLAN_FUZZ_SOURCE_DIR)\n",
               dir.c_str());
  std::abort();
}

}  // namespace

const std::vector<BundledDomain>& bundled_domains() {
  static const std::vector<BundledDomain> domains = [] {
    std::vector<BundledDomain> result;
    for (const fs::path& file : sorted_files(source_dir() / "domains", ".pddl")) {
      try {
        result.push_back({file.string(), planner::pddl::parse_domain(planner::read_text_file(file),
                                                                     file.string())});
      } catch (const planner::InputError& e) {
        std::fprintf(stderr, "fuzz: skipping %s: %s\n", file.c_str(), e.what());
      }
    }
    if (result.empty()) missing_data(source_dir());
    return result;
  }();
  return domains;
}

const std::vector<BundledTask>& bundled_tasks() {
  static const std::vector<BundledTask> tasks = [] {
    std::vector<BundledTask> result;
    const fs::path root = source_dir();
    for (const fs::path& problem : sorted_files(root / "problems", ".pddl")) {
      const fs::path domain = root / "domains" / problem.parent_path().filename() / "domain.pddl";
      try {
        result.push_back(
            {domain.string(), problem.string(),
             planner::pddl::load_task(domain.string(), problem.string(), {}, nullptr)});
      } catch (const planner::InputError& e) {
        std::fprintf(stderr, "fuzz: skipping %s: %s\n", problem.c_str(), e.what());
      }
    }
    if (result.empty()) missing_data(root);
    return result;
  }();
  return tasks;
}

}  // namespace fleetplan::fuzz
