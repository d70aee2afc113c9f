// End-to-end tests of `fleetplan plan` and `fleetplan validate` on temporal domains (durative
// actions): the temporal route is taken, the plan comes out in the IPC temporal format with its
// makespan, it validates, and the exit codes are the classical ones.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "tests/app/cli_run.h"

namespace {

using fleetplan::test::CliRun;
using fleetplan::test::slurp;
using fleetplan::test::temp_file;

CliRun run(const std::string& args) { return fleetplan::test::fleetplan(args); }

std::string repo(const std::string& relative) {
  return std::string(FLEETPLAN_SOURCE_DIR) + "/" + relative;
}

// The figure after "; makespan = ", or -1.
double makespan_of(const std::string& plan_text) {
  std::smatch m;
  if (!std::regex_search(plan_text, m, std::regex("; makespan = ([0-9.]+)"))) return -1;
  return std::stod(m[1].str());
}

const std::string kTurtleDomain = repo("domains/rosplan-turtlebot/domain.pddl");
const std::string kTurtleProblem = repo("problems/rosplan-turtlebot/initial_state_problem.pddl");
const std::string kIrosDomain = repo("domains/rosplan-iros/domain.pddl");
const std::string kIrosProblem = repo("problems/rosplan-iros/problem_w5_m4_g2.pddl");

TEST(TemporalCli, PlanPrintsIpcTemporalFormatWithMakespan) {
  const CliRun r = run("plan " + kTurtleDomain + " " + kTurtleProblem);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // "0.000: (goto_waypoint kenny wp0 wp1)  [60.000]"
  EXPECT_TRUE(std::regex_search(
      r.out, std::regex(R"(^0\.000: \([a-z_]+( [a-z0-9_]+)*\)  \[[0-9]+\.[0-9]{3}\])",
                        std::regex::multiline)))
      << r.out;
  const double makespan = makespan_of(r.out);
  EXPECT_GT(makespan, 0) << r.out;
  EXPECT_LE(makespan, 11.007 + 1e-6) << r.out;  // OPTIC's makespan (optic.tsv)
}

TEST(TemporalCli, PlannedPlanValidates) {
  const std::string plan = temp_file("iros.plan", "");
  const CliRun p = run("plan " + kIrosDomain + " " + kIrosProblem + " --plan-file " + plan);
  ASSERT_EQ(p.exit_code, 0);
  EXPECT_GT(makespan_of(slurp(plan)), 0) << slurp(plan);
  const CliRun v = run("validate " + kIrosDomain + " " + kIrosProblem + " " + plan);
  EXPECT_EQ(v.exit_code, 0) << v.out;
  EXPECT_NE(v.out.find("VALID"), std::string::npos) << v.out;
  EXPECT_EQ(v.out.find("INVALID"), std::string::npos) << v.out;
}

TEST(TemporalCli, ValidateReportsTheFirstViolationWithExitCode1) {
  const CliRun p = run("plan " + kTurtleDomain + " " + kTurtleProblem);
  ASSERT_EQ(p.exit_code, 0);
  // Halve every duration: the durations break the domain's (= ?duration ...) constraints.
  const std::string halved =
      std::regex_replace(p.out, std::regex(R"(\[([0-9]+)\.([0-9]+)\])"), "[0.$1]");
  const CliRun v =
      run("validate " + kTurtleDomain + " " + kTurtleProblem + " " + temp_file("bad.plan", halved));
  EXPECT_EQ(v.exit_code, 1) << v.out;
  EXPECT_NE(v.out.find("INVALID"), std::string::npos) << v.out;
  // An empty plan: the goal is not met.
  const CliRun empty = run("validate " + kTurtleDomain + " " + kTurtleProblem + " " +
                           temp_file("empty.plan", "; nothing\n"));
  EXPECT_EQ(empty.exit_code, 1) << empty.out;
}

const char* kTinyDomain = R"(
(define (domain tiny)
  (:requirements :strips :durative-actions :timed-initial-literals)
  (:predicates (open) (done) (ready))
  (:durative-action work :parameters ()
    :duration (= ?duration 5)
    :condition (and (at start (ready)) (at end (open)))
    :effect (at end (done)))))";

TEST(TemporalCli, DeadlineTooEarlyIsUnsolvableExit3) {
  const std::string domain = temp_file("tiny-domain.pddl", kTinyDomain);
  // (open) only in [1, 3): a 5-long action cannot both start after 0 and end inside it.
  const std::string problem = temp_file("tiny-problem.pddl", R"(
(define (problem tiny-1) (:domain tiny)
  (:init (ready) (at 1 (open)) (at 3 (not (open))))
  (:goal (done)))
)");
  EXPECT_EQ(run("plan " + domain + " " + problem).exit_code, 3);
  // With the window wide enough it solves: the exit code above is the TIL, not the domain.
  const std::string wide = temp_file("tiny-wide.pddl", R"(
(define (problem tiny-2) (:domain tiny)
  (:init (ready) (at 1 (open)) (at 30 (not (open))))
  (:goal (done)))
)");
  const CliRun r = run("plan " + domain + " " + wide);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NEAR(makespan_of(r.out), 5, 1e-6) << r.out;
}

TEST(TemporalCli, BrokenTemporalDomainIsInputErrorExit2) {
  const std::string domain = temp_file("broken-domain.pddl", R"(
(define (domain tiny)
  (:requirements :strips :durative-actions)
  (:predicates (done))
  (:durative-action work :parameters ()
    :duration (= ?duration 5)
    :condition (at start (undeclared))
    :effect (at end (done))))
)");
  const std::string problem = temp_file(
      "broken-problem.pddl", "(define (problem p) (:domain tiny) (:init) (:goal (done)))");
  EXPECT_EQ(run("plan " + domain + " " + problem).exit_code, 2);
  EXPECT_EQ(
      run("plan " + temp_file("missing-paren.pddl", "(define (domain") + " " + problem).exit_code,
      2);
}

TEST(TemporalCli, ClassicalDomainsStillTakeTheClassicalRoute) {
  const CliRun r = run("plan " + repo("domains/blocks/domain.pddl") + " " +
                       repo("problems/blocks/probBLOCKS-4-1.pddl"));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("makespan"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cost"), std::string::npos) << r.out;
}

}  // namespace
