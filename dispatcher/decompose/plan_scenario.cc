#include "dispatcher/decompose/plan_scenario.h"

#include <algorithm>
#include <chrono>
#include <future>
#include <map>
#include <stdexcept>

#include "dispatcher/decompose/task_plan_pool.h"

namespace fleetplan::dispatcher {

int PlannedScenario::failed() const {
  return static_cast<int>(
      std::count_if(tasks.begin(), tasks.end(), [](const PlannedTask& t) { return !t.ok; }));
}

PlannedScenario plan_scenario(const Scenario& base, const std::vector<TaskPlanRequest>& requests,
                              const DecomposeMapping& mapping, int threads) {
  std::map<std::string, int> task_index;
  for (int i = 0; i < static_cast<int>(base.tasks.size()); ++i) task_index[base.tasks[i].id] = i;
  for (const TaskPlanRequest& r : requests) {
    if (!task_index.count(r.task_id)) {
      throw std::invalid_argument("a plan request names no task of the scenario: " + r.task_id);
    }
  }

  const auto t0 = std::chrono::steady_clock::now();
  PlannedScenario out;
  std::vector<std::shared_future<PlannedTask>> futures;
  {
    TaskPlanPool pool(mapping, TaskPlanPool::Options{threads});
    out.threads = pool.threads();
    for (const TaskPlanRequest& r : requests) futures.push_back(pool.submit(r));
    for (auto& f : futures) out.tasks.push_back(f.get());
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::map<std::string, const PlannedTask*> planned;
  for (const PlannedTask& t : out.tasks) planned[t.task_id] = &t;
  out.scenario = base;
  out.scenario.tasks.clear();
  for (const Task& task : base.tasks) {
    const auto it = planned.find(task.id);
    if (it == planned.end()) {
      out.scenario.tasks.push_back(task);
    } else if (it->second->ok) {
      Task copy = task;
      copy.graph = it->second->graph;
      out.scenario.tasks.push_back(std::move(copy));
    }
  }
  return out;
}

}  // namespace fleetplan::dispatcher
