// `fleetplan serve` end to end: the scripted session of the paper's experiment 1
// (problems/live/paper-exp1-session.jsonl) piped into the built executable; the command
// sequence, the error replies for the two bad lines and the summary are checked.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

const std::string kLive = std::string(FLEETPLAN_SOURCE_DIR) + "/problems/live/";

struct Served {
  int exit_code = -1;
  std::vector<nlohmann::json> lines;
};

// `cat SESSION | fleetplan serve ARGS`, stdout read line by line through a pipe.
Served serve(const std::string& session, const std::string& args) {
  const std::string command =
      "cat '" + kLive + session + "' | '" + FLEETPLAN_BINARY + "' serve " + args + " 2>/dev/null";
  Served served;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return served;
  std::string line;
  for (int c; (c = std::fgetc(pipe)) != EOF;) {
    if (c != '\n') {
      line += static_cast<char>(c);
      continue;
    }
    served.lines.push_back(nlohmann::json::parse(line));
    line.clear();
  }
  const int status = pclose(pipe);
  served.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return served;
}

std::string describe(const nlohmann::json& j) {
  std::string out = j["command"].get<std::string>();
  for (const char* key : {"robot", "task", "action", "field"}) {
    if (j.contains(key)) out += " " + j[key].get<std::string>();
  }
  return out;
}

TEST(ServeTest, ExperimentOneTheWaitingTurtleBotGetsTheEmergencyTask) {
  const Served served = serve("paper-exp1-session.jsonl", "'" + kLive + "paper-exp1-fleet.yaml'");
  EXPECT_EQ(served.exit_code, 0);
  std::vector<std::string> got;
  for (const auto& j : served.lines) got.push_back(describe(j));
  // The default auction gives the pick to UR5 #1 when it is ready (when the approach is done).
  const std::vector<std::string> expected = {"assign turtlebot1 1 approach",
                                             "assign turtlebot1 1 carry",
                                             "goto turtlebot1 1 approach",
                                             "start turtlebot1 1 approach",
                                             "assign ur5_1 1 pick",
                                             "start ur5_1 1 pick",
                                             "assign turtlebot1 2 go",
                                             "goto turtlebot1 2 go",
                                             "error time",
                                             "start turtlebot1 2 go",
                                             "error robot",
                                             "task_done 2",
                                             "goto turtlebot1 1 carry",
                                             "start turtlebot1 1 carry",
                                             "task_done 1",
                                             "summary"};
  EXPECT_EQ(got, expected);
  ASSERT_FALSE(served.lines.empty());
  const auto& summary = served.lines.back();
  EXPECT_EQ(summary["tasks_done"], 2);
  EXPECT_NEAR(summary["total_wait"].get<double>(), 0.289, 1e-3);  // TurtleBot #1 only
  // The error replies name the input line (comments count as lines).
  EXPECT_EQ(served.lines[8]["line"], 8);
}

TEST(ServeTest, GreedySendsTheOtherTurtleBot) {
  const Served served =
      serve("paper-exp1-session.jsonl", "--policy greedy '" + kLive + "paper-exp1-fleet.yaml'");
  EXPECT_EQ(served.exit_code, 0);
  bool emergency_to_turtlebot2 = false;
  for (const auto& j : served.lines) {
    if (j["command"] == "assign" && j.value("action", "") == "go") {
      emergency_to_turtlebot2 = j["robot"] == "turtlebot2";
    }
  }
  EXPECT_TRUE(emergency_to_turtlebot2);
}

// problems/live/hospital-session.jsonl: the hospital's world, live - tray-b is loaded where
// tray-a left the tray (ward A); its load fails, the arm sees the tray back in the pharmacy,
// and tray-b is planned again from there.
TEST(ServeTest, TheHospitalIsServedFromItsWorldAndAFailedLoadIsPlannedAgain) {
  const Served served = serve("hospital-session.jsonl", "'" + std::string(FLEETPLAN_SOURCE_DIR) +
                                                            "/problems/e2e/hospital-world.yaml'");
  EXPECT_EQ(served.exit_code, 0);
  std::vector<std::string> tray_b_loads;
  int replanned = 0, errors = 0;
  std::vector<std::string> first_world;
  for (const auto& j : served.lines) {
    const std::string command = j["command"];
    errors += command == "error";
    if (command == "assign" && j["task"] == "tray-b" && j["capability"] == "pick") {
      tray_b_loads.push_back(j["action"].get<std::string>() + "@" + j["place"].get<std::string>());
    }
    if (command == "replanned" && j["task"] == "tray-b") ++replanned;
    if (command == "world" && first_world.empty()) {
      first_world = j["facts"].get<std::vector<std::string>>();
      EXPECT_FALSE(j["in_flight"].empty());  // tray-a's steps under way
    }
  }
  EXPECT_EQ(errors, 0);
  EXPECT_EQ(replanned, 1);
  EXPECT_EQ(tray_b_loads, (std::vector<std::string>{"load@ward-a", "load@2@pharmacy"}));
  EXPECT_EQ(first_world,
            (std::vector<std::string>{"(item-at gauze pharmacy)", "(item-at tray pharmacy)"}));
  ASSERT_FALSE(served.lines.empty());
  const auto& summary = served.lines.back();
  EXPECT_EQ(summary["tasks_done"], 3);
  EXPECT_EQ(summary["replans"], 1);
  EXPECT_EQ(summary["action_failures"], 1);
  EXPECT_TRUE(summary["execution_check"]["violations"].empty()) << summary.dump();
  EXPECT_EQ(summary["execution_check"]["goals"], 3);
}

TEST(ServeTest, AnUnreadableFleetFileIsAnInputError) {
  const Served served = serve("paper-exp1-session.jsonl", "/nonexistent/fleet.yaml");
  EXPECT_EQ(served.exit_code, 2);
}

}  // namespace
