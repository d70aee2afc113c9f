// Every instance of the benchmark suite parses and builds; every temporal benchmark parses into
// the AST and load_task names the construct it cannot plan with. Also a large generated problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/pddl/front_end.h"

namespace fleetplan::planner::pddl {
namespace {

namespace fs = std::filesystem;

const fs::path kShared = FLEETPLAN_SHARED_DIR;

TEST(PddlBenchmarks, EverySuiteInstanceBuilds) {
  const fs::path suite = fs::path(FLEETPLAN_SOURCE_DIR) / "bench" / "baselines" / "suite.tsv";
  if (!fs::exists(kShared / "benchmarks")) GTEST_SKIP() << "no shared data at " << kShared;
  std::ifstream in(suite);
  std::string line;
  std::getline(in, line);  // header
  int built = 0, rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::istringstream columns(line);
    std::string domain, domain_file, problem_file;
    columns >> domain >> domain_file >> problem_file;
    const fs::path base = kShared / "benchmarks";
    SCOPED_TRACE(problem_file);
    std::vector<Diagnostic> warnings;
    try {
      const LiftedTask task =
          load_task(base / domain_file, base / problem_file, FrontEndOptions{}, &warnings);
      EXPECT_FALSE(task.actions.empty());
      EXPECT_EQ(task.objects_of_type.size(), task.types.size());
      ++built;
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_EQ(built, rows);
  EXPECT_GE(rows, 300);
}

// The temporal files: every PDDL file except a plan log that ROSPlan ships with a .pddl name.
std::vector<fs::path> temporal_files() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(kShared / "benchmarks-temporal")) {
    if (entry.path().extension() == ".pddl") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool is_domain(const std::string& text) {
  const auto define = text.find("(define");
  const auto domain = text.find("(domain", define);
  const auto problem = text.find("(problem", define);
  return domain != std::string::npos && (problem == std::string::npos || domain < problem);
}

TEST(PddlBenchmarks, EveryTemporalFileParses) {
  if (!fs::exists(kShared / "benchmarks-temporal")) GTEST_SKIP() << "no shared data";
  int domains = 0, problems = 0;
  for (const fs::path& file : temporal_files()) {
    SCOPED_TRACE(file.string());
    const std::string text = read_text_file(file);
    const std::string name = file.filename().string();
    if (name == "test_plan.pddl") {  // OPTIC's output, not PDDL
      EXPECT_THROW(parse_domain(text, file), SyntaxError);
    } else if (name == "test_problem_invalid_syntax.pddl") {  // "(defie (problem ..."
      const auto e = [&] {
        try {
          parse_problem(text, file);
        } catch (const SyntaxError& error) {
          return std::string(error.message());
        }
        return std::string("no error");
      }();
      EXPECT_EQ(e, "expected 'define', found 'defie'");
    } else if (is_domain(text)) {
      EXPECT_NO_THROW(parse_domain(text, file));
      ++domains;
    } else {
      EXPECT_NO_THROW(parse_problem(text, file));
      ++problems;
    }
  }
  EXPECT_GE(domains, 12);
  EXPECT_GE(problems, 240);
}

void expect_durative_unsupported(const fs::path& domain, const fs::path& problem) {
  SCOPED_TRACE(domain.string() + " " + problem.string());
  try {
    load_task(domain, problem, FrontEndOptions{}, nullptr);
    ADD_FAILURE() << "built a LiftedTask from a temporal domain";
  } catch (const UnsupportedFeature& e) {
    EXPECT_EQ(e.message(),
              "durative actions are planned by the temporal planner (fleetplan plan); this "
              "front end takes classical domains only");
    EXPECT_EQ(e.where().file, domain.string());
    EXPECT_NE(e.where().line_text.find(":durative-action"), std::string::npos)
        << e.where().line_text;
  }
}

// load_task on each temporal domain with its first problem names what it cannot plan with.
TEST(PddlBenchmarks, TemporalDomainsAreUnsupportedByName) {
  const fs::path temporal = kShared / "benchmarks-temporal";
  if (!fs::exists(temporal)) GTEST_SKIP() << "no shared data";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(temporal / "ipc2011")) {
    // One domain file, or one per instance (openstacks, parc-printer).
    const fs::path single = entry.path() / "domain.pddl";
    const fs::path domain =
        fs::exists(single) ? single : entry.path() / "domains" / "domain-1.pddl";
    expect_durative_unsupported(domain, entry.path() / "instances" / "instance-1.pddl");
    ++checked;
  }
  EXPECT_EQ(checked, 12);
  const fs::path rosplan = temporal / "rosplan";
  expect_durative_unsupported(rosplan / "demos" / "domain_turtlebot.pddl",
                              rosplan / "demos" / "problem_turtlebot.pddl");
  expect_durative_unsupported(rosplan / "turtlebot" / "domain.pddl",
                              rosplan / "turtlebot" / "initial_state_problem.pddl");
  expect_durative_unsupported(rosplan / "iros" / "domain_robot_delivery.pddl",
                              rosplan / "iros" / "problem_w6_m4_g3_deadlines.pddl");
}

TEST(PddlBenchmarks, RosplanClassicalDomainsBuild) {
  const fs::path rosplan = kShared / "benchmarks-temporal" / "rosplan";
  if (!fs::exists(rosplan)) GTEST_SKIP() << "no shared data";
  const LiftedTask test = load_task(rosplan / "test_domain" / "domain.pddl",
                                    rosplan / "test_domain" / "test_problem.pddl", {}, nullptr);
  EXPECT_EQ(test.domain_name, "test_domain");
  EXPECT_EQ(test.actions.size(), 1u);
  const LiftedTask amazon = load_task(rosplan / "amazon" / "domain.pddl",
                                      rosplan / "amazon" / "problem.pddl", {}, nullptr);
  EXPECT_EQ(amazon.actions.size(), 6u);
}

// Thousands of objects and initial atoms; the time is measured in bench/, not here.
TEST(PddlBenchmarks, LargeGeneratedProblem) {
  const std::string domain =
      "(define (domain big) (:requirements :typing) (:types node)\n"
      "  (:predicates (edge ?a ?b - node) (at ?a - node))\n"
      "  (:action go :parameters (?a ?b - node) :precondition (and (at ?a) (edge ?a ?b))\n"
      "   :effect (and (not (at ?a)) (at ?b))))";
  constexpr int kNodes = 5000;
  std::string problem = "(define (problem big1) (:domain big) (:objects";
  for (int i = 0; i < kNodes; ++i) problem += " n" + std::to_string(i);
  problem += " - node) (:init (at n0)";
  for (int i = 0; i + 1 < kNodes; ++i) {
    problem += " (edge n" + std::to_string(i) + " n" + std::to_string(i + 1) + ")";
  }
  problem += ") (:goal (at n" + std::to_string(kNodes - 1) + ")))";
  const LiftedTask task = build_task(domain, "big.pddl", problem, "big1.pddl", {}, nullptr);
  EXPECT_EQ(task.objects.size(), static_cast<std::size_t>(kNodes));
  EXPECT_EQ(task.init.size(), static_cast<std::size_t>(kNodes));
  EXPECT_EQ(task.objects_of_type[task.find_type("node")].size(), static_cast<std::size_t>(kNodes));
}

TEST(PddlFrontEndFiles, MissingFile) {
  try {
    load_task("/nonexistent/domain.pddl", "/nonexistent/p.pddl", {}, nullptr);
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_EQ(e.where().file, "/nonexistent/domain.pddl");
    EXPECT_EQ(e.message(), "no such file");
  }
}

TEST(PddlFrontEndFiles, DirectoryIsNotAFile) {
  const std::string dir = FLEETPLAN_SOURCE_DIR;
  try {
    read_text_file(dir);
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_EQ(e.message(), "is a directory");
    EXPECT_EQ(std::string(e.what()), dir + ": error: is a directory");
  }
}

}  // namespace
}  // namespace fleetplan::planner::pddl
