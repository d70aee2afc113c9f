// The integer cost of a ground operator, from the action's cost expression and the static
// function values of :init.
#pragma once

#include <map>
#include <set>
#include <utility>
#include <vector>

#include "planner/errors.h"
#include "planner/lifted_task.h"
#include "planner/normalize/normalized_task.h"

namespace fleetplan::planner {

class ActionCostEvaluator {
 public:
  explicit ActionCostEvaluator(const LiftedTask& task);

  // 1 when the task has no action costs; 0 for an action without a cost effect in a task with
  // costs (as Fast Downward). A non-integer cost is rounded (one warning per schema); a negative
  // cost or a function without a value throws SemanticError.
  int cost(const NormalAction& action, const std::vector<int>& binding,
           const std::string& operator_name, std::vector<Diagnostic>* warnings);

 private:
  double evaluate(const NumericExpression& e, const std::vector<int>& binding,
                  const NormalAction& action, const std::string& operator_name) const;

  const LiftedTask& task_;
  std::map<std::pair<int, std::vector<int>>, double> values_;
  std::set<int> warned_schemas_;
};

}  // namespace fleetplan::planner
