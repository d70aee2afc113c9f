// The negative-test helpers of the scenario reader tests - the one way they expect a
// positioned ScenarioError: scenario_error() runs a reader and returns its error;
// expect_error() checks a plain scenario's error against a marker in the text, error_at() a
// planning scenario's against a line.
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <optional>
#include <stdexcept>
#include <string>

#include "dispatcher/io/planning_scenario.h"
#include "dispatcher/io/scenario_error.h"
#include "dispatcher/io/scenario_reader.h"

namespace fleetplan::dispatcher::testing_io {

// Runs `read()`, expecting a ScenarioError: returns it, or nothing (with a test failure) when
// there is no error or another kind of exception.
template <class Read>
std::optional<ScenarioError> scenario_error(Read read) {
  try {
    read();
  } catch (const ScenarioError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ScenarioError: " << e.what();
    return std::nullopt;
  }
  ADD_FAILURE() << "no error";
  return std::nullopt;
}

struct Position {
  int line = 0;
  int column = 0;
};

// 1-based line and column of the `nth` occurrence of `marker` in `text`.
inline Position position_of(const std::string& text, const std::string& marker, int nth = 0) {
  std::size_t at = text.find(marker);
  for (int i = 0; i < nth && at != std::string::npos; ++i) at = text.find(marker, at + 1);
  if (at == std::string::npos) throw std::logic_error("marker not in text: " + marker);
  Position p{1, 1};
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else {
      ++p.column;
    }
  }
  return p;
}

// Reads `yaml`, expects a ScenarioError whose message contains `message` and whose position is
// the `nth` occurrence of `marker`.
inline void expect_error(const std::string& yaml, const std::string& message,
                         const std::string& marker, int nth = 0) {
  const Position expected = position_of(yaml, marker, nth);
  const auto e = scenario_error([&] { read_scenario(yaml, "bad.yaml"); });
  if (!e) return;
  EXPECT_NE(e->message().find(message), std::string::npos) << e->what();
  EXPECT_EQ(e->where().file, "bad.yaml");
  EXPECT_EQ(e->where().line, expected.line) << e->what();
  EXPECT_EQ(e->where().column, expected.column) << e->what();
  const std::string prefix = "bad.yaml:" + std::to_string(expected.line) + ":" +
                             std::to_string(expected.column) + ": error: ";
  EXPECT_EQ(std::string(e->what()).rfind(prefix, 0), 0u) << e->what();
  EXPECT_NE(std::string(e->what()).find('^'), std::string::npos) << "no caret: " << e->what();
}

// Reads `text` as the planning scenario `file`, expecting a ScenarioError at `line`; returns its
// text (empty, with a test failure, when there is none).
inline std::string error_at(const std::string& text, const std::string& file, int line) {
  const auto e = scenario_error([&] { read_planning_scenario(text, file); });
  if (!e) return "";
  EXPECT_EQ(e->where().line, line) << e->what();
  return e->what();
}

inline const std::string kRobots = R"(robots:
  - {name: r1, capabilities: {move: 0.9}, position: [0, 0]}
)";
inline const std::string kTasks = R"(tasks:
  - {id: t1, actions: [{capability: move, at: [1, 1], duration: 1}]}
)";

}  // namespace fleetplan::dispatcher::testing_io
