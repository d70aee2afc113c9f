// The event log as JSON lines: one object per simulator Event, in time order, e.g.
//   {"time":1.0,"kind":"assigned","robot":"turtlebot1","task":"1","action":"move"}
// Empty fields are left out. Meant for replay tools and for grepping a run.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>

#include "dispatcher/sim/result.h"

namespace fleetplan::dispatcher {

nlohmann::ordered_json event_json(const Event& event);

// One line per event; each line also names the policy, so that logs can be concatenated.
void write_event_log(std::ostream& out, const SimulationResult& result);

}  // namespace fleetplan::dispatcher
