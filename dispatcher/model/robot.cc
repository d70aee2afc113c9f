#include "dispatcher/model/robot.h"

namespace fleetplan::dispatcher {

Availability availability(RobotState state, int current_priority) {
  switch (state) {
    case RobotState::kIdle:
    case RobotState::kWaiting:
      return Availability::kAvailable;
    case RobotState::kTravelling:
    case RobotState::kExecuting:
    case RobotState::kPaused:
      return current_priority >= 2 /* Priority::kEmergency */ ? Availability::kInEmergency
                                                              : Availability::kInNormal;
    case RobotState::kFailed:
      // A failed robot must not bid at all; InEmergency is the flag that bids on nothing.
      return Availability::kInEmergency;
  }
  return Availability::kAvailable;
}

const char* to_string(RobotState state) {
  switch (state) {
    case RobotState::kIdle:
      return "idle";
    case RobotState::kTravelling:
      return "travelling";
    case RobotState::kWaiting:
      return "waiting";
    case RobotState::kExecuting:
      return "executing";
    case RobotState::kPaused:
      return "paused";
    case RobotState::kFailed:
      return "failed";
  }
  return "?";
}

const char* to_string(Availability availability) {
  switch (availability) {
    case Availability::kAvailable:
      return "Available";
    case Availability::kInNormal:
      return "InNormal";
    case Availability::kInEmergency:
      return "InEmergency";
  }
  return "?";
}

}  // namespace fleetplan::dispatcher
