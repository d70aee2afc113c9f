// The error the scenario reader throws.
//
// A ScenarioError is an InputError (the `fleetplan` executable exits 2) whose message starts with
// the path of the offending field, and whose location is that field's line and column:
//
//   exp2.yaml:41:13: error: robots[2].capabilities.pick: suitability must be in (0, 1], got 1.5
//           pick: 1.5
//                 ^
#pragma once

#include "planner/errors.h"

namespace fleetplan::dispatcher {

class ScenarioError : public planner::InputError {
 public:
  using planner::InputError::InputError;
};

}  // namespace fleetplan::dispatcher
