// Gantt charts of simulated runs as one SVG document.
//
// One chart per run (compare stacks one per policy, each with its title), all on the same time
// scale so that they can be compared by eye. In each chart: a row per robot; per segment a bar
// labelled with its task id - execution a solid bar in the task's colour, travel a thin bar,
// waiting a hatched bar - emergency work outlined in red and marked "!"; release marks (small
// triangles with the task id) on the time axis, which has ticks in minutes; one legend on top.
// Elements carry classes ("segment execute", "segment travel", "segment wait", "emergency",
// "release", "robot-row", "chart") for styling and for tests.
#pragma once

#include <string>
#include <vector>

#include "dispatcher/model/scenario.h"
#include "dispatcher/sim/result.h"

namespace fleetplan::dispatcher {

struct GanttOptions {
  double width = 1000;       // pixels, whole document
  double label_width = 110;  // robot names
  double row_height = 26;
  double bar_height = 18;
};

std::string render_gantt_svg(const Scenario& scenario, const std::vector<SimulationResult>& runs,
                             const GanttOptions& options = {});

// Writes the SVG to `path`; throws planner::FileError when the file cannot be written.
void write_gantt_svg(const std::string& path, const Scenario& scenario,
                     const std::vector<SimulationResult>& runs, const GanttOptions& options = {});

}  // namespace fleetplan::dispatcher
