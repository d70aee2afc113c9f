// Running the built `fleetplan` executable from a test: exit code, stdout and stderr.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fleetplan::test {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
  std::string all() const { return out + err; }
};

// These tests run the executable and link none of its libraries, so not planner::read_text_file.
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A folder of the running test's own (gtest's temporary directory + the test's name).
inline std::filesystem::path test_temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    (std::string("fleetplan-") + info->test_suite_name() + "-" +
                                     info->name());
  std::filesystem::create_directories(dir);
  return dir;
}

// A file with the given text in the test's folder; returns its path.
inline std::string temp_file(const std::string& name, const std::string& text) {
  const auto path = test_temp_dir() / name;
  std::ofstream(path) << text;
  return path.string();
}

// Runs `fleetplan <args>`; args are shell words, quoted by the caller where needed.
inline CliRun fleetplan(const std::string& args) {
  const std::filesystem::path dir = test_temp_dir();
  const std::string command = std::string("'") + FLEETPLAN_BINARY + "' " + args + " >'" +
                              (dir / "stdout").string() + "' 2>'" + (dir / "stderr").string() +
                              "' </dev/null";
  const int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(dir / "stdout");
  run.err = slurp(dir / "stderr");
  return run;
}

}  // namespace fleetplan::test
