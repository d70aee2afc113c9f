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
  }
  return "?";
}

}  // namespace fleetplan::dispatcher
