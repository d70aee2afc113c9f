#include "tests/planner/validate/corpus_check.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/pddl/front_end.h"

namespace fleetplan::planner::testing {

void check_plan_file(const std::string& domain_file, const std::string& problem_file,
                     const std::string& plan_file, MutationStats* stats) {
  SCOPED_TRACE(plan_file);
  std::vector<Diagnostic> warnings;
  const LiftedTask task = pddl::load_task(domain_file, problem_file, {}, &warnings);
  const Plan plan = read_plan_file(plan_file);
  ASSERT_TRUE(plan.stated_cost.has_value()) << "the reference plans all state their cost";
  const ValidationReport report = validate_plan(task, plan);
  ASSERT_TRUE(report.valid) << report.format(task);
  EXPECT_EQ(report.steps, static_cast<int>(plan.steps.size()));
  EXPECT_DOUBLE_EQ(report.cost, *plan.stated_cost);
  check_mutations(task, plan, stats);
}

std::vector<SuiteInstance> suite_with_plans(const std::string& shared_dir) {
  namespace fs = std::filesystem;
  std::vector<SuiteInstance> out;
  if (!fs::is_directory(shared_dir + "/baselines/plans")) return out;
  std::ifstream in(std::string(FLEETPLAN_SOURCE_DIR) + "/bench/baselines/suite.tsv");
  if (!in) return out;
  std::string line;
  std::getline(in, line);  // header: domain, domain_file, problem_file
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string domain, domain_file, problem_file;
    if (!std::getline(row, domain, '\t') || !std::getline(row, domain_file, '\t') ||
        !std::getline(row, problem_file, '\t')) {
      continue;
    }
    const std::string problem = fs::path(problem_file).stem().string();
    const std::string plan = shared_dir + "/baselines/plans/" + domain + "/" + problem + ".plan";
    if (!fs::exists(plan)) continue;  // Fast Downward did not solve it
    out.push_back({domain, shared_dir + "/benchmarks/" + domain_file,
                   shared_dir + "/benchmarks/" + problem_file, plan});
  }
  return out;
}

}  // namespace fleetplan::planner::testing
