#include "dispatcher/decompose/release_planner.h"

#include <fmt/format.h>

#include <chrono>
#include <stdexcept>

namespace fleetplan::dispatcher {

double PlanningLatency::delay(const PlannedTask& task) const {
  switch (kind) {
    case Kind::kNone:
      return 0;
    case Kind::kFixed:
      return minutes;
    case Kind::kMeasured:
      return task.planning_seconds * scale / 60.0;
  }
  return 0;
}

std::string PlanningLatency::describe() const {
  switch (kind) {
    case Kind::kNone:
      return "none";
    case Kind::kFixed:
      return fmt::format("{} min", minutes);
    case Kind::kMeasured:
      return fmt::format("measured x{}", scale);
  }
  return "?";
}

ReleasePlanner::ReleasePlanner(const Scenario& scenario, std::vector<TaskPlanRequest> requests,
                               DecomposeMapping mapping, const Options& options)
    : requests_(std::move(requests)),
      latency_(options.latency),
      pool_(std::move(mapping), TaskPlanPool::Options{options.threads}) {
  std::map<std::string, int> task_index;
  for (int i = 0; i < static_cast<int>(scenario.tasks.size()); ++i) {
    task_index[scenario.tasks[i].id] = i;
  }
  for (int i = 0; i < static_cast<int>(requests_.size()); ++i) {
    if (!task_index.count(requests_[i].task_id)) {
      throw std::invalid_argument("a plan request names no task of the scenario: " +
                                  requests_[i].task_id);
    }
    request_of_[requests_[i].task_id] = i;
  }
  // All ahead, in release order: the pool plans the earliest first, as many at once as it has
  // threads, while the simulation runs.
  for (const TaskPlanRequest& request : requests_) futures_.push_back(pool_.submit(request));
}

TaskSource ReleasePlanner::source() {
  return [this](int, const Task& task, double) -> std::optional<ReleasedTask> {
    const auto it = request_of_.find(task.id);
    if (it == request_of_.end()) return std::nullopt;
    const auto t0 = std::chrono::steady_clock::now();
    const PlannedTask& planned = futures_[it->second].get();
    waited_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ReleasedTask out;
    out.planned = planned.ok;
    if (!planned.ok) {
      out.reason = fmt::format("{}: {}", to_string(planned.failure), planned.error);
      return out;
    }
    out.graph = planned.graph;
    out.delay = latency_.delay(planned);
    return out;
  };
}

std::vector<PlannedTask> ReleasePlanner::results() const {
  std::vector<PlannedTask> out;
  for (const auto& future : futures_) out.push_back(future.get());
  return out;
}

Scenario ReleasePlanner::planned_scenario(const Scenario& base) const {
  Scenario out = base;
  for (Task& task : out.tasks) {
    const auto it = request_of_.find(task.id);
    if (it == request_of_.end()) continue;
    const PlannedTask& planned = futures_[it->second].get();
    task.graph = planned.ok ? planned.graph : ActionGraph{};
  }
  return out;
}

}  // namespace fleetplan::dispatcher
