#include "dispatcher/report/event_log.h"

namespace fleetplan::dispatcher {

nlohmann::ordered_json event_json(const Event& event) {
  nlohmann::ordered_json line = {{"time", event.time}, {"kind", to_string(event.kind)}};
  if (!event.robot.empty()) line["robot"] = event.robot;
  if (!event.task.empty()) line["task"] = event.task;
  if (!event.action.empty()) line["action"] = event.action;
  if (!event.detail.empty()) line["detail"] = event.detail;
  return line;
}

void write_event_log(std::ostream& out, const SimulationResult& result) {
  for (const Event& event : result.events) {
    nlohmann::ordered_json line = event_json(event);
    line["policy"] = result.policy;
    out << line.dump() << "\n";
  }
}

}  // namespace fleetplan::dispatcher
