#include "dispatcher/sim/result.h"

namespace fleetplan::dispatcher {

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::kTaskReleased:
      return "task_released";
    case EventKind::kAuction:
      return "auction";
    case EventKind::kAssigned:
      return "assigned";
    case EventKind::kUnassigned:
      return "unassigned";
    case EventKind::kDeparted:
      return "departed";
    case EventKind::kArrived:
      return "arrived";
    case EventKind::kStarted:
      return "started";
    case EventKind::kPreempted:
      return "preempted";
    case EventKind::kResumed:
      return "resumed";
    case EventKind::kCompleted:
      return "completed";
    case EventKind::kTaskCompleted:
      return "task_completed";
    case EventKind::kDeadlineMissed:
      return "deadline_missed";
    case EventKind::kActionUnassignable:
      return "action_unassignable";
    case EventKind::kRobotFailed:
      return "robot_failed";
    case EventKind::kRobotRecovered:
      return "robot_recovered";
    case EventKind::kRobotJoined:
      return "robot_joined";
    case EventKind::kRobotLeft:
      return "robot_left";
    case EventKind::kActionFailed:
      return "action_failed";
    case EventKind::kTaskReplanned:
      return "task_replanned";
    case EventKind::kTaskFailed:
      return "task_failed";
  }
  return "?";
}

const char* to_string(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::kTravel:
      return "travel";
    case SegmentKind::kWait:
      return "wait";
    case SegmentKind::kExecute:
      return "execute";
    case SegmentKind::kDown:
      return "down";
    case SegmentKind::kAborted:
      return "aborted";
  }
  return "?";
}

}  // namespace fleetplan::dispatcher
