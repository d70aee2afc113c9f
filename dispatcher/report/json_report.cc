#include "dispatcher/report/json_report.h"

#include <cmath>
#include <map>

#include "dispatcher/report/comparison.h"

namespace fleetplan::dispatcher {

namespace {

using json = nlohmann::ordered_json;

// -1 (never happened) and +inf (no deadline) both become null.
json time_or_null(double minutes) {
  if (minutes < 0 || !std::isfinite(minutes)) return nullptr;
  return minutes;
}

json robot_json(const RobotMetrics& m) {
  return {{"robot", m.robot}, {"wait", m.wait}, {"travel", m.travel},
          {"busy", m.busy},   {"idle", m.idle}, {"actions_done", m.actions_done},
          {"down", m.down}};
}

json task_json(const TaskOutcome& t, const std::vector<const ActionOutcome*>& actions) {
  json items = json::array();
  for (const ActionOutcome* action : actions) {
    const ActionOutcome& a = *action;
    json item = {{"action", a.action},
                 {"robot", a.robot.empty() ? json(nullptr) : json(a.robot)},
                 {"done", a.done},
                 {"start", time_or_null(a.start)},
                 {"end", time_or_null(a.end)}};
    if (!a.done) item["reason"] = a.reason;
    items.push_back(std::move(item));
  }
  return {{"id", t.id},
          {"emergency", t.emergency},
          {"release", t.release},
          {"deadline", time_or_null(t.deadline)},
          {"first_start", time_or_null(t.first_start)},
          {"completion", time_or_null(t.completion)},
          {"done", t.done},
          {"deadline_missed", t.deadline_missed},
          {"actions", std::move(items)}};
}

}  // namespace

json policy_json(const SimulationResult& result) {
  const Metrics& m = result.metrics;
  json robots = json::array();
  for (const RobotMetrics& r : m.robots) robots.push_back(robot_json(r));
  json tasks = json::array();
  // The actions of each task, in the run's order (scenarios may have thousands of tasks).
  std::map<std::string, std::vector<const ActionOutcome*>> actions_of;
  for (const ActionOutcome& a : result.actions) actions_of[a.task].push_back(&a);
  for (const TaskOutcome& t : result.tasks) tasks.push_back(task_json(t, actions_of[t.id]));
  json unfinished = json::array();
  for (const ActionOutcome& a : result.actions) {
    if (a.done) continue;
    unfinished.push_back({{"task", a.task}, {"action", a.action}, {"reason", a.reason}});
  }
  double round_seconds = 0;
  for (const RoundStatistics& r : result.rounds) round_seconds += r.seconds;
  // Robot faults, joins and leaves, in time order (the event log has the cancelled actions).
  json fleet_events = json::array();
  for (const Event& e : result.events) {
    if (e.kind != EventKind::kRobotFailed && e.kind != EventKind::kRobotRecovered &&
        e.kind != EventKind::kRobotJoined && e.kind != EventKind::kRobotLeft)
      continue;
    fleet_events.push_back(
        {{"time", e.time}, {"robot", e.robot}, {"kind", to_string(e.kind)}, {"reason", e.detail}});
  }
  return {{"policy", result.policy},
          {"total_wait", m.total_wait},
          {"makespan", m.makespan},
          {"mean_completion", m.mean_completion},
          {"emergency_response",
           has_emergency_tasks(result) ? json(m.emergency_response) : json(nullptr)},
          {"deadline_misses", m.deadline_misses},
          {"busy_cv", m.busy_cv},
          {"mean_response", m.mean_response},
          {"total_travel", m.total_travel},
          {"total_busy", m.total_busy},
          {"total_idle", m.total_idle},
          {"tasks_done", m.tasks_done},
          {"tasks_total", m.tasks_total},
          {"actions_not_done", m.actions_not_done},
          {"robot_faults", m.robot_faults},
          {"lost_work", m.lost_work},
          {"action_failures", m.action_failures},
          {"replans", m.replans},
          {"replanning_seconds", m.replanning_seconds},
          {"tasks_recovered", m.tasks_recovered},
          {"fleet_events", std::move(fleet_events)},
          {"rounds", result.rounds.size()},
          {"round_seconds", round_seconds},
          {"robots", std::move(robots)},
          {"tasks", std::move(tasks)},
          {"unfinished", std::move(unfinished)}};
}

json report_json(const Scenario& scenario, const std::vector<SimulationResult>& results) {
  json policies = json::array();
  for (const SimulationResult& r : results) policies.push_back(policy_json(r));
  json report = {{"scenario", scenario.name},
                 {"source_file", scenario.source_file},
                 {"robots", scenario.robots.size()},
                 {"tasks", scenario.tasks.size()},
                 {"policies", std::move(policies)}};
  json comparison = json::object();
  if (const auto change = wait_change_vs_greedy(results, "auction")) {
    comparison["wait_change_auction_vs_greedy_percent"] = *change;
  }
  if (const auto change = wait_change_vs_greedy(results, "auction-paper")) {
    comparison["wait_change_auction_paper_vs_greedy_percent"] = *change;
  }
  if (!comparison.empty()) report["comparison"] = std::move(comparison);
  return report;
}

}  // namespace fleetplan::dispatcher
