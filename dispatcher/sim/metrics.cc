// Metrics of one run (result.h), from the Gantt segments and the outcomes alone, so that a
// report can recompute them from a saved result. A live session's compaction folded the
// finished part of its run into result.compacted: the sums start from there.
#include <algorithm>
#include <cmath>
#include <set>
#include <map>

#include "dispatcher/sim/simulator.h"

namespace fleetplan::dispatcher {

void add_bar(const Segment& segment, RobotMetrics& robot, double& lost_work) {
  const double length = segment.end - segment.start;
  switch (segment.kind) {
    case SegmentKind::kTravel:
      robot.travel += length;
      break;
    case SegmentKind::kWait:
      robot.wait += length;
      break;
    case SegmentKind::kExecute:
      robot.busy += length;
      break;
    case SegmentKind::kAborted:  // the robot was busy; the work was lost to a fault
      robot.busy += length;
      lost_work += length;
      break;
    case SegmentKind::kDown:
      break;
  }
}

Metrics compute_metrics(const Scenario& scenario, const SimulationResult& result) {
  Metrics metrics;
  const CompactedRun& before = result.compacted;
  std::map<std::string, int> index;
  for (const Robot& robot : scenario.robots) {
    index.emplace(robot.name, static_cast<int>(metrics.robots.size()));
    metrics.robots.push_back(RobotMetrics{robot.name});
  }
  for (const RobotMetrics& folded : before.robots) {
    auto it = index.find(folded.robot);
    if (it != index.end()) metrics.robots[it->second] = folded;
  }
  metrics.lost_work = before.lost_work;
  metrics.makespan = before.makespan;
  metrics.actions_not_done = before.actions_not_done;
  for (const Segment& segment : result.segments) {
    auto it = index.find(segment.robot);
    if (it != index.end()) add_bar(segment, metrics.robots[it->second], metrics.lost_work);
  }
  for (const ActionOutcome& action : result.actions) {
    if (action.done) {
      metrics.makespan = std::max(metrics.makespan, action.end);
      auto it = index.find(action.robot);
      if (it != index.end()) ++metrics.robots[it->second].actions_done;
    } else if (!action.replaced) {
      ++metrics.actions_not_done;
    }
  }
  const auto add_down = [&](const Segment& segment) {
    auto it = index.find(segment.robot);
    if (segment.kind != SegmentKind::kDown || it == index.end()) return;
    metrics.robots[it->second].down +=
        std::max(0.0, std::min(segment.end, metrics.makespan) - segment.start);
  };
  for (const Segment& segment : before.down) add_down(segment);
  for (const Segment& segment : result.segments) add_down(segment);
  metrics.robot_faults = before.robot_faults;
  metrics.action_failures = before.action_failures;
  metrics.replans = before.replans;
  metrics.tasks_recovered = before.tasks_recovered;
  std::set<std::string> failed_tasks(before.failed_tasks.begin(), before.failed_tasks.end());
  for (const Event& event : result.events) {
    metrics.robot_faults += event.kind == EventKind::kRobotFailed;
    metrics.action_failures += event.kind == EventKind::kActionFailed;
    metrics.replans += event.kind == EventKind::kTaskReplanned;
    if (event.kind == EventKind::kActionFailed) failed_tasks.insert(event.task);
  }
  metrics.replanning_seconds = result.replanning_seconds;
  for (const TaskOutcome& task : result.tasks) {
    metrics.tasks_recovered += task.done && failed_tasks.count(task.id) > 0;
  }
  for (RobotMetrics& robot : metrics.robots) {
    robot.idle =
        std::max(0.0, metrics.makespan - robot.wait - robot.travel - robot.busy - robot.down);
    metrics.total_wait += robot.wait;
    metrics.total_travel += robot.travel;
    metrics.total_busy += robot.busy;
    metrics.total_idle += robot.idle;
  }
  int started = before.tasks_started, completed = before.tasks_done,
      emergencies = before.emergencies_started;
  metrics.tasks_total = before.tasks_total;
  metrics.tasks_done = before.tasks_done;
  metrics.deadline_misses = before.deadline_misses;
  metrics.mean_response = before.response_sum;
  metrics.mean_completion = before.completion_sum;
  metrics.emergency_response = before.emergency_response_sum;
  for (const TaskOutcome& task : result.tasks) {
    ++metrics.tasks_total;
    if (task.first_start >= 0) {
      ++started;
      metrics.mean_response += task.first_start - task.release;
      if (task.emergency) {
        ++emergencies;
        metrics.emergency_response += task.first_start - task.release;
      }
    }
    if (task.done) {
      ++completed;
      ++metrics.tasks_done;
      metrics.mean_completion += task.completion - task.release;
    }
    if (task.deadline_missed) ++metrics.deadline_misses;
  }
  if (started > 0) metrics.mean_response /= started;
  if (completed > 0) metrics.mean_completion /= completed;
  if (emergencies > 0) metrics.emergency_response /= emergencies;
  const int n = static_cast<int>(metrics.robots.size());
  if (n > 0) {
    const double mean = metrics.total_busy / n;
    double variance = 0;
    for (const RobotMetrics& robot : metrics.robots)
      variance += (robot.busy - mean) * (robot.busy - mean);
    variance /= n;
    metrics.busy_cv = mean > 0 ? std::sqrt(variance) / mean : 0.0;
  }
  return metrics;
}

}  // namespace fleetplan::dispatcher
