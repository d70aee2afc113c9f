// Plans tasks concurrently: each submitted request is one isolated plan instance
// (task_planner.h) run on a small thread pool (boost::asio::thread_pool). The caller gets a
// future per task and waits only for the tasks it needs now - `fleetplan run` submits every task
// in release order and the simulation waits, at each release, for that task's future only
// (release_planner.h); a live dispatcher submits a task when it is released and collects it
// when it is planned.
//
// The mapping is shared read-only by every instance; nothing else is shared. Memory limits are
// process-wide (resident set size), so with several threads a limit counts every instance.
#pragma once

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>
#include <future>
#include <memory>
#include <type_traits>

#include "dispatcher/decompose/task_planner.h"

namespace fleetplan::dispatcher {

class TaskPlanPool {
 public:
  struct Options {
    int threads = 0;  // 0: std::thread::hardware_concurrency(), at least 1
  };

  TaskPlanPool(DecomposeMapping mapping, const Options& options);
  explicit TaskPlanPool(DecomposeMapping mapping) : TaskPlanPool(std::move(mapping), Options{}) {}
  // Waits for the instances still running.
  ~TaskPlanPool();
  TaskPlanPool(const TaskPlanPool&) = delete;
  TaskPlanPool& operator=(const TaskPlanPool&) = delete;

  // Queues the request (first come, first planned); never throws for a bad task.
  std::shared_future<PlannedTask> submit(TaskPlanRequest request);
  // Queues any job (the world's chain of goal tasks, release_planner.h).
  template <typename F>
  std::shared_future<std::invoke_result_t<F>> run(F job);
  const DecomposeMapping& mapping() const { return *mapping_; }
  int threads() const { return threads_; }

 private:
  std::shared_ptr<const DecomposeMapping> mapping_;
  int threads_ = 1;
  boost::asio::thread_pool pool_;
};

template <typename F>
std::shared_future<std::invoke_result_t<F>> TaskPlanPool::run(F job) {
  auto task = std::make_shared<std::packaged_task<std::invoke_result_t<F>()>>(std::move(job));
  std::shared_future<std::invoke_result_t<F>> result = task->get_future().share();
  boost::asio::post(pool_, [task] { (*task)(); });
  return result;
}

}  // namespace fleetplan::dispatcher
