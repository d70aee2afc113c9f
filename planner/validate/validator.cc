#include "planner/validate/validator.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "planner/validate/axiom_evaluator.h"
#include "planner/validate/formula_evaluator.h"
#include "planner/validate/formula_printer.h"
#include "planner/validate/world_state.h"

namespace fleetplan::planner {

using Kind = ValidationFailure::Kind;

const char* to_string(Kind kind) {
  switch (kind) {
    case Kind::kUnknownAction:
      return "unknown action";
    case Kind::kWrongArity:
      return "wrong number of arguments";
    case Kind::kUnknownObject:
      return "unknown object";
    case Kind::kWrongType:
      return "argument of the wrong type";
    case Kind::kUnsatisfiedPrecondition:
      return "unsatisfied precondition";
    case Kind::kUndefinedCost:
      return "undefined action cost";
    case Kind::kUnmetGoal:
      return "goal not reached";
    case Kind::kCostMismatch:
      return "stated cost differs";
  }
  return "?";
}

namespace {

std::string number(double x) {
  if (std::isfinite(x) && x == std::round(x) && std::fabs(x) < 1e15) {
    return std::to_string(static_cast<long long>(x));
  }
  std::ostringstream out;
  out.precision(10);
  out << x;
  return out.str();
}

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& item : items) s += (s.empty() ? "" : ", ") + item;
  return s;
}

std::string type_names(const LiftedTask& task, const std::vector<int>& types) {
  if (types.empty()) return "object";
  if (types.size() == 1) return task.types[types[0]].name;
  std::string s = "(either";
  for (int t : types) s += " " + task.types[t].name;
  return s + ")";
}

std::string function_to_string(const LiftedTask& task, const GroundAtom& application) {
  std::string s = "(" + task.functions[application.predicate].name;
  for (int a : application.args) s += " " + task.objects[a].name;
  return s + ")";
}

template <typename T>
std::unordered_map<std::string, int> index_by_name(const std::vector<T>& items) {
  std::unordered_map<std::string, int> index;
  for (int i = 0; i < static_cast<int>(items.size()); ++i) index.emplace(items[i].name, i);
  return index;
}

}  // namespace

void apply_action(const Action& action, std::vector<int>& binding, const AtomSet& current,
                  FormulaEvaluator& eval, AtomSet& state) {
  // Every effect condition sees the state before the step; the sets apply afterwards.
  std::vector<GroundAtom> adds, deletes;
  for (const Effect& effect : action.effects) {
    eval.search(effect.variables, {}, binding, current, [&] {
      if (eval.holds(effect.condition, binding, current)) {
        (effect.negated ? deletes : adds).push_back(eval.instantiate(effect.atom, binding));
      }
      return false;
    });
  }
  for (const GroundAtom& g : deletes) state.erase(g);
  for (GroundAtom& g : adds) state.insert(std::move(g));
}

ValidationReport validate_plan(const LiftedTask& task, const Plan& plan,
                               const ValidateOptions& options) {
  FormulaEvaluator eval(task);
  AxiomStateView view(task, eval);
  const auto actions = index_by_name(task.actions);
  const auto objects = index_by_name(task.objects);
  AtomSet state = initial_state(task);
  std::vector<int> binding(eval.max_slots(), -1);
  ValidationReport report;

  for (int i = 0; i < static_cast<int>(plan.steps.size()); ++i) {
    const PlanStep& step = plan.steps[i];
    const auto fail = [&](Kind kind, std::vector<std::string> details) {
      report.failure = ValidationFailure{kind, i, std::move(details), step.to_string(), step.where};
      return report;
    };
    const auto a = actions.find(step.action);
    if (a == actions.end()) return fail(Kind::kUnknownAction, {step.action});
    const Action& action = task.actions[a->second];
    if (step.args.size() != action.parameters.size()) {
      return fail(Kind::kWrongArity,
                  {std::to_string(action.parameters.size()), std::to_string(step.args.size())});
    }
    std::fill(binding.begin(), binding.end(), -1);
    for (std::size_t j = 0; j < step.args.size(); ++j) {
      const auto o = objects.find(step.args[j]);
      if (o == objects.end()) return fail(Kind::kUnknownObject, {step.args[j]});
      const Variable& parameter = action.parameters[j];
      // An empty type list is the front end's "untyped": anything fits.
      if (!parameter.types.empty() && !task.fits(o->second, parameter.types)) {
        return fail(Kind::kWrongType, {std::to_string(j + 1), step.args[j],
                                       task.types[task.objects[o->second].type].name,
                                       type_names(task, parameter.types)});
      }
      binding[parameter.slot] = o->second;
    }

    const AtomSet& current = view.of(state);
    if (!eval.holds(action.precondition, binding, current)) {
      return fail(Kind::kUnsatisfiedPrecondition,
                  explain_false(task, eval, action.precondition, binding, current));
    }
    double cost = 1;
    if (task.has_action_costs) {
      cost = 0;
      GroundAtom missing;
      if (action.cost) {
        const auto value = eval.evaluate(*action.cost, binding, &missing);
        if (!value) return fail(Kind::kUndefinedCost, {function_to_string(task, missing)});
        cost = *value;
      }
    }

    apply_action(action, binding, current, eval, state);
    report.steps += 1;
    report.cost += cost;
  }

  if (options.check_goal) {
    const AtomSet& final_state = view.of(state);
    std::fill(binding.begin(), binding.end(), -1);
    if (!eval.holds(task.goal, binding, final_state)) {
      report.failure = ValidationFailure{Kind::kUnmetGoal, -1,
                                         explain_false(task, eval, task.goal, binding, final_state),
                                         "", SourceLocation{plan.file, 0, 0, {}}};
      return report;
    }
  }
  // Written as "not within tolerance" so that a stated NaN ("; cost = nan") is a mismatch too.
  if (options.check_stated_cost && plan.stated_cost &&
      !(std::fabs(*plan.stated_cost - report.cost) <=
        1e-6 * std::max(1.0, std::fabs(report.cost)))) {
    report.failure = ValidationFailure{Kind::kCostMismatch,
                                       -1,
                                       {number(*plan.stated_cost), number(report.cost)},
                                       "",
                                       plan.stated_cost_where};
    return report;
  }
  report.valid = true;
  spdlog::debug("validated {}: {} steps, cost {}, {} atoms in the final state", plan.file,
                report.steps, report.cost, state.size());
  return report;
}

std::string ValidationReport::format(const LiftedTask& /*task*/) const {
  if (valid) return "VALID: " + std::to_string(steps) + " steps, cost " + number(cost);
  if (!failure) return "INVALID";
  const ValidationFailure& f = *failure;
  const std::vector<std::string>& d = f.details;
  std::string s = "INVALID: ";
  if (f.step >= 0) s += "step " + std::to_string(f.step + 1) + " " + f.step_text + ": ";
  switch (f.kind) {
    case Kind::kUnknownAction:
      s += "unknown action " + d.at(0);
      break;
    case Kind::kWrongArity:
      s += "the action takes " + d.at(0) + " argument" + (d.at(0) == "1" ? "" : "s") +
           ", the step gives " + d.at(1);
      break;
    case Kind::kUnknownObject:
      s += "unknown object " + d.at(0);
      break;
    case Kind::kWrongType:
      s += "argument " + d.at(0) + " (" + d.at(1) + ") is of type " + d.at(2) + ", expected " +
           d.at(3);
      break;
    case Kind::kUnsatisfiedPrecondition:
      s += "unsatisfied precondition " + join(d);
      break;
    case Kind::kUndefinedCost:
      s += "the action's cost uses " + d.at(0) + ", which :init does not define";
      break;
    case Kind::kUnmetGoal:
      s += "goal not reached after " + std::to_string(steps) + " steps: " + join(d);
      break;
    case Kind::kCostMismatch:
      s += "the plan states cost " + d.at(0) + " but its cost is " + d.at(1);
      break;
  }
  if (f.where.known()) {
    s += "\n  at " + f.where.file + ":" + std::to_string(f.where.line);
  } else if (!f.where.file.empty()) {
    s += "\n  in " + f.where.file;
  }
  return s;
}

}  // namespace fleetplan::planner
