// The negative-test helper of the scenario reader tests: read a YAML text, expect a
// ScenarioError whose message contains a text and whose position is that of a marker.
#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "dispatcher/io/scenario_error.h"
#include "dispatcher/io/scenario_reader.h"

namespace fleetplan::dispatcher::testing_io {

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
  try {
    read_scenario(yaml, "bad.yaml");
    ADD_FAILURE() << "no error; expected: " << message;
  } catch (const ScenarioError& e) {
    EXPECT_NE(e.message().find(message), std::string::npos) << e.what();
    EXPECT_EQ(e.where().file, "bad.yaml");
    EXPECT_EQ(e.where().line, expected.line) << e.what();
    EXPECT_EQ(e.where().column, expected.column) << e.what();
    const std::string prefix = "bad.yaml:" + std::to_string(expected.line) + ":" +
                               std::to_string(expected.column) + ": error: ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find('^'), std::string::npos) << "no caret: " << e.what();
  }
}

inline const std::string kRobots = R"(robots:
  - {name: r1, capabilities: {move: 0.9}, position: [0, 0]}
)";
inline const std::string kTasks = R"(tasks:
  - {id: t1, actions: [{capability: move, at: [1, 1], duration: 1}]}
)";

}  // namespace fleetplan::dispatcher::testing_io
