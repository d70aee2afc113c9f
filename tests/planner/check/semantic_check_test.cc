// The differential check (planner/check/semantic_check.h), CI-sized: it finds the differences
// planted in a ground task, and finds none on the repository's own domains and, when ../shared
// is present, on the smallest suite instance of every shared benchmark domain. The whole
// collection is bench/semantics' job (bench/semantics/README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "planner/check/instances.h"
#include "planner/check/semantic_check.h"
#include "planner/ground/grounder.h"

namespace fleetplan::planner::check {
namespace {

namespace fs = std::filesystem;
using Kind = SemanticDifference::Kind;

struct Instance {
  std::string name;  // "domain/problem", for the test name
  std::string domain_file, problem_file;
};

// Small budgets: the walks cover the first few hundred states.
SemanticCheckOptions ci_options() {
  SemanticCheckOptions o;
  o.bfs_states = 120;
  o.random_walks = 4;
  o.walk_length = 25;
  o.time_limit_s = 3;
  o.progress_interval_s = 0;
  return o;
}

// Both groundings of the instance: no differences.
void expect_no_differences(const Instance& instance) {
  const LiftedTask lifted = load_checked_task(instance.domain_file, instance.problem_file);
  for (const bool complete : {true, false}) {
    GroundOptions ground_options;
    ground_options.remove_irrelevant = !complete;
    const GroundTask task = ground(lifted, nullptr, ground_options);
    SemanticCheckOptions options = ci_options();
    options.complete = complete;
    const SemanticCheckReport report = check_semantics(lifted, task, options);
    EXPECT_TRUE(report.ok()) << (complete ? "complete" : "planner")
                             << " grounding: " << report.format();
    EXPECT_GT(report.states, 0u);
  }
}

// The smallest problem of every domain in domains/, wherever in problems/ (problems/e2e/ holds
// those of the robot domains: service, factory, waypoints).
std::vector<Instance> repository_instances() {
  std::vector<Instance> out;
  for (const BenchmarkInstance& i : find_instances(FLEETPLAN_SOURCE_DIR, 1)) {
    out.push_back({i.domain, i.domain_file.string(), i.problem_file.string()});
  }
  return out;
}

// The first instance of every domain of bench/baselines/suite.tsv (the suite lists a domain's
// instances by size, under ../shared/benchmarks); a placeholder when ../shared is absent, so
// the skip shows.
std::vector<Instance> shared_instances() {
  const fs::path shared = FLEETPLAN_SHARED_DIR;
  if (!fs::is_directory(shared / "benchmarks")) return {{"no_shared_data", "", ""}};
  std::ifstream in(fs::path(FLEETPLAN_SOURCE_DIR) / "bench" / "baselines" / "suite.tsv");
  std::vector<Instance> out;
  std::map<std::string, bool> seen;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string domain, domain_file, problem_file;
    if (!std::getline(cells, domain, '\t') || !std::getline(cells, domain_file, '\t') ||
        !std::getline(cells, problem_file, '\t') || seen[domain]) {
      continue;
    }
    seen[domain] = true;
    out.push_back({domain, (shared / "benchmarks" / domain_file).string(),
                   (shared / "benchmarks" / problem_file).string()});
  }
  if (out.empty()) out.push_back({"no_shared_data", "", ""});
  return out;
}

std::string test_name(const ::testing::TestParamInfo<Instance>& param) {
  std::string s = param.param.name;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

class RepositoryDomains : public ::testing::TestWithParam<Instance> {};

TEST_P(RepositoryDomains, GroundAndLiftedSemanticsAgree) {
  expect_no_differences(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Repo, RepositoryDomains, ::testing::ValuesIn(repository_instances()),
                         test_name);

class SharedDomains : public ::testing::TestWithParam<Instance> {};

TEST_P(SharedDomains, GroundAndLiftedSemanticsAgree) {
  if (GetParam().domain_file.empty()) GTEST_SKIP() << FLEETPLAN_SHARED_DIR << " is absent";
  expect_no_differences(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Suite, SharedDomains, ::testing::ValuesIn(shared_instances()), test_name);

// --- the check finds what is wrong ---------------------------------------------------------

class PlantedDifferences : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string root = FLEETPLAN_SOURCE_DIR;
    lifted_ = load_checked_task(root + "/domains/power-restore/domain.pddl",
                                root + "/problems/power-restore/chain.pddl");
    task_ = ground(lifted_, nullptr, GroundOptions{.remove_irrelevant = false});
  }

  OperatorId find(const std::string& name) const {
    for (OperatorId o = 0; o < task_.num_operators(); ++o) {
      if (task_.operators[o].name == name) return o;
    }
    ADD_FAILURE() << "no operator " << name;
    return 0;
  }

  FactId fact(const std::string& name) const {
    for (FactId f = 0; f < task_.num_facts(); ++f) {
      if (task_.facts[f].name == name) return f;
    }
    ADD_FAILURE() << "no fact " << name;
    return 0;
  }

  // The check on the changed task reports a difference of `kind` (with this action, if any).
  void expect_found(Kind kind, const std::string& action = "") {
    SemanticCheckOptions options = ci_options();
    options.max_reported = 1000;
    const SemanticCheckReport report = check_semantics(lifted_, task_, options);
    EXPECT_FALSE(report.ok());
    const bool found = std::any_of(
        report.reported.begin(), report.reported.end(), [&](const SemanticDifference& d) {
          return d.kind == kind && (action.empty() || d.action == action);
        });
    EXPECT_TRUE(found) << "expected a difference: " << to_string(kind) << " " << action << "\n"
                       << report.format();
  }

  LiftedTask lifted_;
  GroundTask task_;
};

TEST_F(PlantedDifferences, NoneInTheTaskAsGrounded) {
  const SemanticCheckReport report = check_semantics(lifted_, task_, ci_options());
  EXPECT_TRUE(report.ok()) << report.format();
  EXPECT_GE(report.states, 8u);  // every reachable state of the chain
}

TEST_F(PlantedDifferences, AMissingOperatorIsApplicableOnlyLifted) {
  task_.operators.erase(task_.operators.begin() + find("(open s2)"));
  expect_found(Kind::kOnlyLiftedApplicable, "(open s2)");
}

TEST_F(PlantedDifferences, AMissingPreconditionIsApplicableOnlyGround) {
  GroundOperator& op = task_.operators[find("(close cb)")];
  op.precondition.neg.clear();  // forgets "no breaker affected" and "cb not closed"
  expect_found(Kind::kOnlyGroundApplicable, "(close cb)");
}

TEST_F(PlantedDifferences, AWrongEffectGivesAnotherSuccessor) {
  GroundOperator& op = task_.operators[find("(open s2)")];
  op.effects.push_back(GroundEffect{{}, fact("(closed s1)"), false});
  expect_found(Kind::kSuccessor, "(open s2)");
}

TEST_F(PlantedDifferences, AMissingAxiomGivesOtherDerivedFacts) {
  const FactId affected = fact("(affected cb)");
  std::erase_if(task_.axioms, [&](const GroundAxiom& ax) { return ax.head == affected; });
  expect_found(Kind::kDerivedFact);
}

TEST_F(PlantedDifferences, AWrongGoalGivesAnotherVerdict) {
  task_.goal.pos.push_back(fact("(closed s2)"));
  std::sort(task_.goal.pos.begin(), task_.goal.pos.end());
  expect_found(Kind::kGoal);
}

TEST_F(PlantedDifferences, AReportedDifferenceCarriesItsPathAndState) {
  task_.operators.erase(task_.operators.begin() + find("(close cb)"));
  SemanticCheckOptions options = ci_options();
  options.random_walks = 0;  // breadth first only: the shortest path
  const SemanticCheckReport report = check_semantics(lifted_, task_, options);
  ASSERT_FALSE(report.reported.empty());
  const SemanticDifference& d = report.reported.front();
  EXPECT_EQ(d.action, "(close cb)");
  EXPECT_EQ(d.path, (std::vector<std::string>{"(wait)"}));  // cb opened by the protection
  EXPECT_EQ(d.state, "(closed s1) (closed s2)");
  EXPECT_NE(report.format().find("path from the initial state: (wait)"), std::string::npos);
}

}  // namespace
}  // namespace fleetplan::planner::check
