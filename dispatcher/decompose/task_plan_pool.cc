#include "dispatcher/decompose/task_plan_pool.h"

#include <algorithm>
#include <boost/asio/post.hpp>
#include <thread>

namespace fleetplan::dispatcher {

namespace {

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace

TaskPlanPool::TaskPlanPool(DecomposeMapping mapping, const Options& options)
    : mapping_(std::make_shared<const DecomposeMapping>(std::move(mapping))),
      threads_(resolve_threads(options.threads)),
      pool_(static_cast<std::size_t>(threads_)) {}

TaskPlanPool::~TaskPlanPool() {
  pool_.join();
}

std::shared_future<PlannedTask> TaskPlanPool::submit(TaskPlanRequest request) {
  auto job = std::make_shared<std::packaged_task<PlannedTask()>>(
      [mapping = mapping_, request = std::move(request)] { return plan_task(request, *mapping); });
  std::shared_future<PlannedTask> result = job->get_future().share();
  boost::asio::post(pool_, [job] { (*job)(); });
  return result;
}

}  // namespace fleetplan::dispatcher
