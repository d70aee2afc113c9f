// A robot of the fleet: what it can do, where it is, how fast it moves.
//
// The paper's Robot = <C, S, V> (docs/method.md, "Model"): C is `capabilities` (each with a
// suitability c in (0, 1]); S is the position, the availability flag and the actions it takes
// part in (kept by the simulator, see sim/); V, its values for actions, is computed by the
// policies from eq. 9.
#pragma once

#include <map>
#include <string>

#include "dispatcher/model/geometry.h"

namespace fleetplan::dispatcher {

// What a robot is doing right now (the simulator's view).
enum class RobotState {
  kIdle,        // holds no action
  kTravelling,  // on its way to the location of an action it holds
  kWaiting,     // at the location, waiting for a predecessor of its action to finish
  kExecuting,   // executing an action
  kPaused,      // reserved: a robot whose own action is paused is executing another one
  kFailed,      // out of service (a fault, or it left; sim/faults.cc)
};

// The paper's availability flag A.
enum class Availability {
  kAvailable,    // no action, or waiting (waiting robots stay free for other work)
  kInNormal,     // executing (or travelling to) an action of a normal task
  kInEmergency,  // executing (or travelling to) an action of an emergency task
};

// docs/method.md: "A is one of Available (no action, or waiting), InNormal (executing an action
// of a normal task), InEmergency (executing an action of an emergency task)". Travelling to an
// action counts as working on it: the robot is committed to that action's task.
Availability availability(RobotState state, int current_priority);

const char* to_string(RobotState state);
const char* to_string(Availability availability);

struct Robot {
  std::string name;
  std::string type;  // abstract robot type, e.g. "mobile", "manipulator"
  // capability name -> suitability c in (0, 1]
  std::map<std::string, double> capabilities;
  Location start;    // initial position
  double speed = 1;  // map units per minute; 0 = fixed (acts only within reach of start)
  double reach = 0;  // for fixed robots: how far from start an action may be

  bool can(const std::string& capability) const { return capabilities.count(capability) > 0; }
  double suitability(const std::string& capability) const {
    auto it = capabilities.find(capability);
    return it == capabilities.end() ? 0.0 : it->second;
  }
  bool is_fixed() const { return speed <= 0; }
};

}  // namespace fleetplan::dispatcher
