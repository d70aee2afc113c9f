// End-to-end tests of the planner side of `fleetplan`: ground and validate, their output, their
// messages on bad input and the documented exit codes (README, "Exit codes").
#include <gtest/gtest.h>

#include <string>

#include "tests/app/cli_run.h"

namespace {

// Output checks look at stdout and stderr together.
struct CliOutput {
  int exit_code = -1;
  std::string output;
};

CliOutput run(const std::string& args) {
  const fleetplan::test::CliRun r = fleetplan::test::fleetplan(args);
  return {r.exit_code, r.all()};
}

std::string repo(const std::string& relative) {
  return std::string(FLEETPLAN_SOURCE_DIR) + "/" + relative;
}

using fleetplan::test::temp_file;

const std::string kBlocksDomain = repo("domains/blocks/domain.pddl");
const std::string kBlocksProblem = repo("problems/blocks/probBLOCKS-4-1.pddl");
const std::string kBlocksPlan = repo("problems/blocks/probBLOCKS-4-1.plan");

TEST(PlannerCli, NoArgumentsPrintsUsageAndExitsWithInputError) {
  const CliOutput r = run("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("usage: fleetplan COMMAND"), std::string::npos) << r.output;
}

TEST(PlannerCli, HelpListsCommandsAndExitCodes) {
  const CliOutput r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("ground"), std::string::npos);
  EXPECT_NE(r.output.find("validate"), std::string::npos);
  EXPECT_NE(r.output.find("3 unsolvable"), std::string::npos);
}

TEST(PlannerCli, UnknownCommandIsAnInputError) {
  const CliOutput r = run("fly");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown command 'fly'"), std::string::npos) << r.output;
}

TEST(PlannerCli, GroundPrintsSizesAndPhaseTimes) {
  const CliOutput r = run("ground " + kBlocksDomain + " " + kBlocksProblem);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* field :
       {"facts", "operators", "axioms", "time parse", "time normalise", "time ground"}) {
    EXPECT_NE(r.output.find(field), std::string::npos) << field << "\n" << r.output;
  }
  // blocks with 4 blocks: pick-up/put-down 4 each, stack/unstack 12 each (no block on itself).
  EXPECT_NE(r.output.find("operators       32\n"), std::string::npos) << r.output;
}

TEST(PlannerCli, GroundHelpDescribesTheCommand) {
  const CliOutput r = run("ground --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("usage: fleetplan ground DOMAIN PROBLEM"), std::string::npos);
}

TEST(PlannerCli, MissingArgumentIsAnInputError) {
  const CliOutput r = run("ground " + kBlocksDomain);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("problem"), std::string::npos) << r.output;
}

TEST(PlannerCli, MissingFileNamesTheFile) {
  const CliOutput r = run("ground /nonexistent/domain.pddl " + kBlocksProblem);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/domain.pddl"), std::string::npos) << r.output;
}

TEST(PlannerCli, DirectoryInsteadOfFileIsAnInputError) {
  const CliOutput r = run("ground " + repo("domains") + " " + kBlocksProblem);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("directory"), std::string::npos) << r.output;
}

TEST(PlannerCli, SyntaxErrorShowsPositionLineAndCaret) {
  const std::string domain = temp_file("broken.pddl",
                                       "(define (domain d)\n"
                                       "  (:predicates (p ?x)\n"
                                       "  (:action a :parameters (?x) :effect (p ?x)))\n");
  const CliOutput r = run("ground " + domain + " " + kBlocksProblem);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("broken.pddl:3:3: error: expected ')' to close (:predicates"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("\n    (:action a"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\n    ^"), std::string::npos) << r.output;
}

TEST(PlannerCli, DurativeActionsAreRefusedAsUnsupported) {
  const std::string domain =
      temp_file("durative.pddl",
                "(define (domain t) (:requirements :durative-actions)\n"
                "  (:predicates (p))\n"
                "  (:durative-action a :parameters () :duration (= ?duration 1)\n"
                "    :condition () :effect (at end (p))))\n");
  const std::string problem =
      temp_file("durative-p.pddl", "(define (problem q) (:domain t) (:init) (:goal (p)))\n");
  const CliOutput r = run("ground " + domain + " " + problem);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("durative.pddl:3:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("planned by the temporal planner"), std::string::npos) << r.output;
}

TEST(PlannerCli, StrictTurnsWarningsIntoErrors) {
  const std::string problem =
      temp_file("foreign.pddl",
                "(define (problem q) (:domain other) (:objects a)\n"
                "  (:init (clear a) (ontable a) (handempty)) (:goal (holding a)))\n");
  EXPECT_EQ(run("ground " + kBlocksDomain + " " + problem).exit_code, 0);
  const CliOutput strict = run("ground --strict " + kBlocksDomain + " " + problem);
  EXPECT_EQ(strict.exit_code, 2);
  EXPECT_NE(strict.output.find("foreign.pddl:1:"), std::string::npos) << strict.output;
}

TEST(PlannerCli, ValidateAcceptsAValidPlan) {
  const CliOutput r = run("validate " + kBlocksDomain + " " + kBlocksProblem + " " + kBlocksPlan);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("VALID"), std::string::npos) << r.output;
}

TEST(PlannerCli, ValidateRejectsATruncatedPlanWithExitCode1) {
  const std::string plan = temp_file("short.plan", "(pick-up b)\n");
  const CliOutput r = run("validate " + kBlocksDomain + " " + kBlocksProblem + " " + plan);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("INVALID"), std::string::npos) << r.output;
}

TEST(PlannerCli, ValidateNamesAnUnknownAction) {
  const std::string plan = temp_file("unknown.plan", "(teleport a b)\n");
  const CliOutput r = run("validate " + kBlocksDomain + " " + kBlocksProblem + " " + plan);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("teleport"), std::string::npos) << r.output;
}

TEST(PlannerCli, CheckFindsNoDifferenceAndSaysSo) {
  const CliOutput r = run("check " + repo("domains/power-restore/domain.pddl") + " " +
                          repo("problems/power-restore/chain.pddl"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("complete grounding"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("planner grounding"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("NO DIFFERENCES"), std::string::npos) << r.output;
}

TEST(PlannerCli, CheckWritesJsonPerGrounding) {
  const CliOutput r =
      run("check " + kBlocksDomain + " " + kBlocksProblem + " --grounding complete --json -q");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"complete\""), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("\"planner\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"differences\": 0"), std::string::npos) << r.output;
}

TEST(PlannerCli, CheckRefusesABadGroundingName) {
  const CliOutput r = run("check " + kBlocksDomain + " " + kBlocksProblem + " --grounding most");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--grounding must be complete, planner or both"), std::string::npos)
      << r.output;
}

}  // namespace
