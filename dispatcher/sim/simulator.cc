#include "dispatcher/sim/simulator.h"

#include <spdlog/spdlog.h>

#include "dispatcher/sim/engine.h"

namespace fleetplan::dispatcher {

SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options) {
  sim_detail::Engine engine(scenario, options);
  SimulationResult result = engine.run();
  const Metrics& m = result.metrics;
  spdlog::debug(
      "{} under {}: {}/{} tasks done, {} rounds, total wait {:.2f}, makespan {:.2f}, busy cv "
      "{:.3f}",
      scenario.name, result.policy, m.tasks_done, m.tasks_total, result.rounds.size(), m.total_wait,
      m.makespan, m.busy_cv);
  return result;
}

}  // namespace fleetplan::dispatcher
