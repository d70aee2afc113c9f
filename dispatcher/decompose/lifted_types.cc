#include "dispatcher/decompose/lifted_types.h"

#include <algorithm>

namespace fleetplan::dispatcher {

std::vector<int> type_indices(const planner::LiftedTask& task,
                              const std::vector<std::string>& names) {
  std::vector<int> types;
  for (const std::string& name : names) {
    if (const int t = task.find_type(name); t >= 0) types.push_back(t);
  }
  return types;
}

bool is_of(const planner::LiftedTask& task, int type, const std::vector<int>& ancestors) {
  return std::any_of(ancestors.begin(), ancestors.end(),
                     [&](int a) { return task.is_subtype(type, a); });
}

bool parameter_is_of(const planner::LiftedTask& task, const planner::Variable& parameter,
                     const std::vector<int>& ancestors) {
  return !parameter.types.empty() && std::all_of(parameter.types.begin(), parameter.types.end(),
                                                 [&](int t) { return is_of(task, t, ancestors); });
}

int parameter_named(const std::vector<planner::Variable>& parameters, const std::string& name) {
  for (std::size_t p = 0; p < parameters.size(); ++p) {
    if (parameters[p].name == name) return static_cast<int>(p);
  }
  return -1;
}

int first_location_parameter(const planner::LiftedTask& task,
                             const std::vector<planner::Variable>& parameters,
                             const std::vector<int>& location_types) {
  for (std::size_t p = 0; p < parameters.size(); ++p) {
    if (parameter_is_of(task, parameters[p], location_types)) return static_cast<int>(p);
  }
  return -1;
}

}  // namespace fleetplan::dispatcher
