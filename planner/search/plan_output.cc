#include "planner/search/plan_output.h"

#include <cstdio>
#include <fstream>

#include "planner/errors.h"
#include "planner/search/search_algorithm.h"

namespace fleetplan::planner {

std::string format_plan(const GroundTask& task, const std::vector<OperatorId>& plan) {
  std::string out;
  for (OperatorId o : plan) {
    out += task.operators[o].name;
    out += '\n';
  }
  out += "; cost = " + std::to_string(plan_cost(task, plan)) +
         (task.has_action_costs ? " (general cost)\n" : " (unit cost)\n");
  return out;
}

void write_plan_file(const std::string& path, const GroundTask& task,
                     const std::vector<OperatorId>& plan) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << format_plan(task, plan);
    if (!out) throw FileError({path, 0, 0, ""}, "cannot write plan file '" + path + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    throw FileError({path, 0, 0, ""}, "cannot write plan file '" + path + "'");
  }
}

}  // namespace fleetplan::planner
