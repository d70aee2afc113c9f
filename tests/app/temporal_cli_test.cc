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

CliRun run(const std::string& args) {
  return fleetplan::test::fleetplan(args);
}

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

// `fleetplan validate ... --reschedule`: the planner's sequential gripper plan becomes a
// schedule in which the two grippers work at once; it is shorter than the sequence.
TEST(TemporalCli, RescheduleValidSequentialPlan) {
  const std::string domain = repo("domains/gripper/domain.pddl");
  const std::string problem = repo("problems/gripper/prob01.pddl");
  const std::string plan = temp_file("gripper.plan", "");
  ASSERT_EQ(run("plan " + domain + " " + problem + " --plan-file " + plan).exit_code, 0);
  const std::string durations = temp_file("durations.yaml", "pick: 2\ndrop: 2\ndefault: 3\n");
  const CliRun r = run("validate " + domain + " " + problem + " " + plan + " --reschedule" +
                       " --durations " + durations);
  ASSERT_EQ(r.exit_code, 0) << r.all();
  EXPECT_NE(r.out.find("VALID"), std::string::npos) << r.out;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(r.out, m, std::regex(R"(; makespan = ([0-9.]+) \(sequential ([0-9.]+)\))")))
      << r.out;
  const double makespan = std::stod(m[1].str()), sequential = std::stod(m[2].str());
  EXPECT_LT(makespan, sequential) << r.out;
  // Steps of the durations given: "[2.000]" for a pick, "[3.000]" for a move.
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(: \(pick [a-z0-9 ]+\)  \[2\.000\])")))
      << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(: \(move [a-z0-9 ]+\)  \[3\.000\])")))
      << r.out;
  // Without a durations file every step lasts 1.
  const CliRun unit = run("validate " + domain + " " + problem + " " + plan + " --reschedule");
  ASSERT_EQ(unit.exit_code, 0) << unit.all();
  EXPECT_EQ(unit.out.find("[2.000]"), std::string::npos) << unit.out;
}

TEST(TemporalCli, RescheduleRefusesBadInput) {
  const std::string domain = repo("domains/gripper/domain.pddl");
  const std::string problem = repo("problems/gripper/prob01.pddl");
  const std::string plan = temp_file("gripper.plan", "");
  ASSERT_EQ(run("plan " + domain + " " + problem + " --plan-file " + plan).exit_code, 0);
  // An unknown schema in the durations file: input error at its position.
  const CliRun bad = run("validate " + domain + " " + problem + " " + plan +
                         " --reschedule --durations " + temp_file("d.yaml", "pik: 2\n"));
  EXPECT_EQ(bad.exit_code, 2) << bad.all();
  EXPECT_NE(bad.err.find("d.yaml:1:1"), std::string::npos) << bad.err;
  // An invalid plan is not rescheduled: exit 1 and no schedule.
  const CliRun invalid = run("validate " + domain + " " + problem + " " +
                             temp_file("bad.plan", "(drop ball1 roomb left)\n") + " --reschedule");
  EXPECT_EQ(invalid.exit_code, 1) << invalid.all();
  EXPECT_EQ(invalid.out.find("makespan"), std::string::npos) << invalid.out;
  // A temporal plan is already scheduled.
  EXPECT_EQ(run("validate " + kTurtleDomain + " " + kTurtleProblem + " " +
                temp_file("t.plan", "0.000: (localise kenny)  [1.000]\n") + " --reschedule")
                .exit_code,
            2);
}

// The bundled temporal end-to-end scenario: both tasks planned by the temporal planner and
// dispatched; loading at the machine comes after the machine is on, and the delivery after it.
TEST(TemporalCli, TemporalScenarioRunsEndToEnd) {
  const CliRun r = run("run " + repo("problems/e2e/iros-temporal.yaml") + " --policy auction");
  ASSERT_EQ(r.exit_code, 0) << r.all();
  const auto start_of = [&](const std::string& action) {
    std::smatch m;
    const std::regex line("\\n\\S+\\s+" + action + R"(\s+[0-9.]+\s+\S+ @([0-9.]+))");
    if (!std::regex_search(r.out, m, line)) return -1.0;
    return std::stod(m[1].str());
  };
  const double on = start_of("switch_machine_on"), load = start_of("wait_load_at_machine"),
               unload = start_of("wait_unload");
  ASSERT_GE(on, 0) << r.out;
  ASSERT_GE(load, 0) << r.out;
  ASSERT_GE(unload, 0) << r.out;
  EXPECT_GE(load, on + 5 - 1e-6) << r.out;       // switching takes the plan's 5
  EXPECT_GE(unload, load + 15 - 1e-6) << r.out;  // loading the plan's 15
  EXPECT_GE(start_of("dock"), start_of("localise") + 60 - 1e-6) << r.out;
}

}  // namespace
