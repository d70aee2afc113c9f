// The reader tests' check of a positioned scenario error.
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <string>

#include "dispatcher/io/planning_scenario.h"
#include "dispatcher/io/scenario_error.h"

namespace fleetplan::dispatcher::testing {

// Reads `text` as the planning scenario `file`, expecting a ScenarioError at `line`; returns its
// message (empty, with a test failure, when there is no error or another kind of exception).
inline std::string scenario_error_at(const std::string& text, const std::string& file, int line) {
  try {
    read_planning_scenario(text, file);
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.where().line, line) << e.what();
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ScenarioError: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no error";
  return "";
}

}  // namespace fleetplan::dispatcher::testing
