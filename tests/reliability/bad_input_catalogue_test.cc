// The bad-input catalogue (issue 6, docs/reliability.md): one test per class of bad input, each
// through the real `fleetplan` executable, asserting the exit code (README, "Exit codes") and
// the message with its position (file:line:column, or the live protocol's line/column/field).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/cli_run.h"

namespace fleetplan {
namespace {

using test::CliRun;
using test::fleetplan;
using test::temp_file;

const std::string kRepo = FLEETPLAN_SOURCE_DIR;
const std::string kBlocksDomain = kRepo + "/domains/blocks/domain.pddl";
const std::string kBlocksProblem = kRepo + "/problems/blocks/probBLOCKS-4-1.pddl";
const std::string kLiveFleet = kRepo + "/problems/live/paper-exp1-fleet.yaml";

std::string quoted(const std::string& path) {
  return "'" + path + "'";
}

// The first `bytes` bytes of the blocks domain (a truncated copy).
std::string blocks_domain_prefix(std::size_t bytes) {
  return test::slurp(kBlocksDomain).substr(0, bytes);
}

constexpr const char* kTinyProblem =
    "(define (problem q) (:domain d) (:init (p)) (:goal (not (p))))\n";

// `fleetplan serve FLEET < input`: the JSON replies (stdout lines) and the exit code.
struct Served {
  int exit_code = -1;
  std::vector<nlohmann::json> replies;
};

Served serve(const std::string& fleet, const std::string& input) {
  const std::string in = temp_file("events.jsonl", input);
  const auto dir = test::test_temp_dir();
  const std::string command = quoted(FLEETPLAN_BINARY) + " serve --no-summary " + quoted(fleet) +
                              " <" + quoted(in) + " >" + quoted((dir / "out").string()) + " 2>" +
                              quoted((dir / "err").string());
  const int status = std::system(command.c_str());
  Served served;
  served.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream out(dir / "out");
  for (std::string line; std::getline(out, line);)
    served.replies.push_back(nlohmann::json::parse(line));
  return served;
}

const char* kOneRobot = R"(robots:
  - {name: r1, capabilities: {move: 1}, position: [0, 0]}
)";

// --- PDDL -------------------------------------------------------------------------------------

TEST(BadInputCatalogue, TruncatedPddl) {
  const std::string domain = temp_file("truncated.pddl", blocks_domain_prefix(400));
  const CliRun run = fleetplan("ground " + quoted(domain) + " " + quoted(kBlocksProblem));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("truncated.pddl:18:10: error: unexpected end of file: expected ')' to "
                         "close (:action pick-up from line 14"),
            std::string::npos)
      << run.err;
}

TEST(BadInputCatalogue, UnbalancedParentheses) {
  const std::string extra =
      temp_file("extra.pddl", test::slurp(kBlocksDomain) + ")\n");  // one ')' too many
  CliRun run = fleetplan("ground " + quoted(extra) + " " + quoted(kBlocksProblem));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("extra.pddl:49:1: error: unbalanced ')': nothing is left open for it to "
                         "close"),
            std::string::npos)
      << run.err;
  const std::string missing = temp_file("missing.pddl", "(define (domain d)\n  (:predicates (p)\n");
  run = fleetplan("ground " + quoted(missing) + " " + quoted(kBlocksProblem));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("missing.pddl:2:19: error: unexpected end of file: expected ')' to close "
                         "(:predicates from line 2"),
            std::string::npos)
      << run.err;
}

TEST(BadInputCatalogue, UnknownRequirementIsAnErrorWithAndWithoutStrict) {
  const std::string domain = temp_file("teleport.pddl",
                                       "(define (domain d)\n"
                                       "  (:requirements :strips :teleportation)\n"
                                       "  (:predicates (p))\n"
                                       "  (:action a :parameters () :precondition (p) :effect "
                                       "(not (p))))\n");
  const std::string problem = temp_file("q.pddl", kTinyProblem);
  for (const char* strict : {"", " --strict"}) {
    const CliRun run = fleetplan("ground " + quoted(domain) + " " + quoted(problem) + strict);
    EXPECT_EQ(run.exit_code, 2) << strict;
    EXPECT_NE(run.err.find("teleport.pddl:2:26: error: unknown requirement ':teleportation'"),
              std::string::npos)
        << run.err;
  }
}

TEST(BadInputCatalogue, UndeclaredRequirementIsAWarningUnlessStrict) {
  const std::string domain = temp_file("undeclared.pddl",
                                       "(define (domain d)\n"
                                       "  (:requirements :strips)\n"
                                       "  (:predicates (p))\n"
                                       "  (:action a :parameters () :precondition (not (p)) "
                                       ":effect (p)))\n");
  const std::string problem =
      temp_file("q.pddl", "(define (problem q) (:domain d) (:init) (:goal (p)))\n");
  CliRun run = fleetplan("ground " + quoted(domain) + " " + quoted(problem));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("undeclared.pddl:4:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(":negative-preconditions"), std::string::npos) << run.err;
  run = fleetplan("ground " + quoted(domain) + " " + quoted(problem) + " --strict");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("undeclared.pddl:4:"), std::string::npos) << run.err;
}

TEST(BadInputCatalogue, UndefinedSymbols) {
  const std::string domain = temp_file("undefined.pddl",
                                       "(define (domain d)\n"
                                       "  (:requirements :strips)\n"
                                       "  (:predicates (p))\n"
                                       "  (:action a :parameters () :precondition (q) :effect "
                                       "(not (p))))\n");
  const std::string problem = temp_file("q.pddl", kTinyProblem);
  CliRun run = fleetplan("ground " + quoted(domain) + " " + quoted(problem));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("undefined.pddl:4:44: error: undefined predicate 'q'"), std::string::npos)
      << run.err;
  const std::string objects =
      temp_file("objects.pddl",
                "(define (problem q) (:domain blocks) (:objects a b)\n"
                "  (:init (clear a) (ontable c) (handempty)) (:goal (on a b)))\n");
  run = fleetplan("ground " + quoted(kBlocksDomain) + " " + quoted(objects));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("objects.pddl:2:29: error: undefined object 'c'"), std::string::npos)
      << run.err;
}

TEST(BadInputCatalogue, PlanNamingAnUnknownAction) {
  const std::string plan = temp_file("fly.plan", "(fly a b)\n");
  const CliRun run = fleetplan("validate " + quoted(kBlocksDomain) + " " + quoted(kBlocksProblem) +
                               " " + quoted(plan));
  EXPECT_EQ(run.exit_code, 1);  // an invalid plan, not an input error
  EXPECT_NE(run.out.find("INVALID: step 1 (fly a b): unknown action fly"), std::string::npos)
      << run.all();
  EXPECT_NE(run.out.find("fly.plan:1"), std::string::npos) << run.all();
}

// --- scenarios ------------------------------------------------------------------------------

TEST(BadInputCatalogue, ScenarioRobotWithNoCapabilities) {
  const std::string scenario = temp_file("nocap.yaml", R"(robots:
  - {name: r1, capabilities: {}, position: [0, 0]}
tasks:
  - {id: t1, actions: [{capability: move, at: [1, 0], duration: 1}]}
)");
  const CliRun run = fleetplan("dispatch " + quoted(scenario));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("nocap.yaml:2:30: error: robots[0].capabilities: a robot needs at least "
                         "one capability"),
            std::string::npos)
      << run.err;
}

// Not an input error: the run finishes (exit 0) and reports the action with the reason.
TEST(BadInputCatalogue, TaskNoRobotCanDoIsReportedNotLost) {
  const std::string scenario = temp_file("weld.yaml", std::string(kOneRobot) + R"(tasks:
  - {id: t1, actions: [{capability: weld, at: [1, 0], duration: 1}]}
)");
  CliRun run = fleetplan("dispatch " + quoted(scenario));
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("task t1 action weld: no robot has capability weld"), std::string::npos)
      << run.out;
  run = fleetplan("dispatch " + quoted(scenario) + " --json");
  ASSERT_EQ(run.exit_code, 0);
  const auto report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report["policies"][0]["unfinished"][0]["reason"], "no robot has capability weld");
}

TEST(BadInputCatalogue, CycleInAnActionGraph) {
  const std::string scenario = temp_file("cycle.yaml", std::string(kOneRobot) + R"(tasks:
  - id: t1
    actions:
      - {name: a, capability: move, at: [1, 0], duration: 1, after: b}
      - {name: b, capability: move, at: [2, 0], duration: 1, after: a}
)");
  const CliRun run = fleetplan("dispatch " + quoted(scenario));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("cycle.yaml:6:7: error: tasks[0].actions: task t1: the action graph has a "
                         "cycle: a -> b -> a"),
            std::string::npos)
      << run.err;
}

TEST(BadInputCatalogue, NegativeDuration) {
  const std::string scenario = temp_file("negative.yaml", std::string(kOneRobot) + R"(tasks:
  - {id: t1, actions: [{capability: move, at: [1, 0], duration: -2}]}
)");
  const CliRun run = fleetplan("dispatch " + quoted(scenario));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("negative.yaml:4:65: error: tasks[0].actions[0].duration: a duration "
                         "must be >= 0 minutes, got -2"),
            std::string::npos)
      << run.err;
}

TEST(BadInputCatalogue, LocationOffTheRoadMap) {
  const std::string scenario = temp_file("offmap.yaml", R"(map:
  waypoints:
    - {name: w0, x: 0, y: 0}
    - {name: w1, x: 4, y: 0}
  edges:
    - {from: w0, to: w1}
robots:
  - {name: r1, capabilities: {move: 1}, position: w0}
tasks:
  - {id: t1, actions: [{capability: move, at: [4, 0.5], duration: 1}]}
)");
  const CliRun run = fleetplan("dispatch " + quoted(scenario));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("offmap.yaml:10:47: error: tasks[0].actions[0].at: (4, 0.5) is off the "
                         "road map: with a map every place must be a waypoint (nearest: 'w1' at "
                         "(4, 0), 0.5 away)"),
            std::string::npos)
      << run.err;
}

TEST(BadInputCatalogue, BadEventInTheEventsSection) {
  const std::string base = std::string(kOneRobot) + R"(tasks:
  - {id: t1, actions: [{capability: move, at: [1, 0], duration: 1}]}
events:
)";
  const std::string unknown =
      temp_file("unknown.yaml", base + "  - {time: 2, robot: r9, kind: fail}\n");
  CliRun run = fleetplan("dispatch " + quoted(unknown));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("unknown.yaml:6:22: error: events[0].robot: unknown robot 'r9' (robots: "
                         "r1)"),
            std::string::npos)
      << run.err;
  const std::string recover =
      temp_file("recover.yaml", base + "  - {time: 2, robot: r1, kind: recover}\n");
  run = fleetplan("dispatch " + quoted(recover));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("recover.yaml:6:32: error: events[0].kind: recover r1 at minute 2: it is "
                         "in service then (only a failed robot can recover)"),
            std::string::npos)
      << run.err;
  const std::string missing = temp_file("notime.yaml", base + "  - {robot: r1, kind: fail}\n");
  run = fleetplan("dispatch " + quoted(missing));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("notime.yaml:6:5: error: events[0]: missing field 'time'"),
            std::string::npos)
      << run.err;
}

// --- live events ----------------------------------------------------------------------------

// A bad line gets an error reply naming line, column and field; the session goes on (exit 0).
TEST(BadInputCatalogue, LiveEventWithAMissingField) {
  const Served served = serve(kLiveFleet,
                              "{\"event\": \"arrived\", \"time\": 1}\n"
                              "{\"event\": \"task\", \"task\": {\"id\": \"x\", \"actions\": "
                              "[{\"capability\": \"move\", \"duration\": 1}]}}\n"
                              "{\"time\": 2}\n");
  EXPECT_EQ(served.exit_code, 0);
  ASSERT_EQ(served.replies.size(), 3u);
  EXPECT_EQ(served.replies[0]["command"], "error");
  EXPECT_EQ(served.replies[0]["line"], 1);
  EXPECT_EQ(served.replies[0]["field"], "robot");
  EXPECT_EQ(served.replies[0]["message"], "missing field 'robot'");
  EXPECT_EQ(served.replies[1]["line"], 2);
  EXPECT_EQ(served.replies[1]["column"], 51);
  EXPECT_EQ(served.replies[1]["field"], "task.actions[0].at");
  EXPECT_EQ(served.replies[1]["message"], "missing field 'at'");
  EXPECT_EQ(served.replies[2]["line"], 3);
  EXPECT_EQ(served.replies[2]["field"], "event");
  EXPECT_EQ(served.replies[2]["message"], "missing field 'event'");
}

// --- files ----------------------------------------------------------------------------------

TEST(BadInputCatalogue, FileThatDoesNotExist) {
  const std::string none = "/nonexistent-fleetplan/x";
  CliRun run = fleetplan("ground " + quoted(none + ".pddl") + " " + quoted(kBlocksProblem));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("/nonexistent-fleetplan/x.pddl: error: no such file"), std::string::npos)
      << run.err;
  run = fleetplan("validate " + quoted(kBlocksDomain) + " " + quoted(kBlocksProblem) + " " +
                  quoted(none + ".plan"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("/nonexistent-fleetplan/x.plan: error:"), std::string::npos) << run.err;
  run = fleetplan("dispatch " + quoted(none + ".yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("cannot read scenario '/nonexistent-fleetplan/x.yaml': no such file"),
            std::string::npos)
      << run.err;
  run = fleetplan("serve " + quoted(none + ".yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("/nonexistent-fleetplan/x.yaml"), std::string::npos) << run.err;
}

TEST(BadInputCatalogue, PathThatIsADirectory) {
  const std::string dir = test::test_temp_dir().string();
  CliRun run = fleetplan("ground " + quoted(dir) + " " + quoted(kBlocksProblem));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(dir + ": error: is a directory"), std::string::npos) << run.err;
  run = fleetplan("dispatch " + quoted(dir));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("cannot read scenario '" + dir + "': is a directory"), std::string::npos)
      << run.err;
  run = fleetplan("serve " + quoted(dir));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("cannot read fleet file '" + dir + "': is a directory"), std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace fleetplan
