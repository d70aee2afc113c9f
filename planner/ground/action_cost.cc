#include "planner/ground/action_cost.h"

#include <cmath>

namespace fleetplan::planner {

ActionCostEvaluator::ActionCostEvaluator(const LiftedTask& task) : task_(task) {
  for (const auto& fv : task.init_values) values_[{fv.function, fv.args}] = fv.value;
}

double ActionCostEvaluator::evaluate(const NumericExpression& e, const std::vector<int>& binding,
                                     const NormalAction& action,
                                     const std::string& operator_name) const {
  using Kind = NumericExpression::Kind;
  auto child = [&](std::size_t i) {
    return evaluate(e.children.at(i), binding, action, operator_name);
  };
  switch (e.kind) {
    case Kind::kConstant:
      return e.value;
    case Kind::kFunction: {
      std::vector<int> args;
      for (const auto& t : e.args) args.push_back(t.is_variable() ? binding[t.index] : t.index);
      auto it = values_.find({e.function, args});
      if (it == values_.end()) {
        std::string term = "(" + task_.functions[e.function].name;
        for (int a : args) {
          term += " ";
          term += task_.objects[a].name;
        }
        term += ")";
        throw SemanticError(action.where, "the cost of " + operator_name + " needs " + term +
                                              ", which has no value in :init");
      }
      return it->second;
    }
    case Kind::kAdd:
      return child(0) + child(1);
    case Kind::kSubtract:
      return e.children.size() == 1 ? -child(0) : child(0) - child(1);
    case Kind::kMultiply:
      return child(0) * child(1);
    case Kind::kDivide:
      return child(0) / child(1);
    case Kind::kNegate:
      return -child(0);
  }
  return 0;
}

int ActionCostEvaluator::cost(const NormalAction& action, const std::vector<int>& binding,
                              const std::string& operator_name, std::vector<Diagnostic>* warnings) {
  if (!task_.has_action_costs) return 1;
  if (!action.cost) return 0;
  const double value = evaluate(*action.cost, binding, action, operator_name);
  if (!std::isfinite(value) || value < 0) {
    throw SemanticError(action.where, "the cost of " + operator_name + " is " +
                                          std::to_string(value) + "; costs must be >= 0");
  }
  const double rounded = std::round(value);
  if (rounded != value && warned_schemas_.insert(action.schema).second && warnings) {
    warnings->push_back({action.where, "action '" + action.name + "' has non-integer costs (e.g. " +
                                           operator_name + " costs " + std::to_string(value) +
                                           "); they are rounded to integers"});
  }
  return static_cast<int>(rounded);
}

}  // namespace fleetplan::planner
