// The problem: objects, initial state, goal and metric.
#include <boost/variant/static_visitor.hpp>
#include <string>
#include <unordered_set>

#include "planner/pddl/build_context.h"

namespace fleetplan::planner::pddl {

namespace {

struct GroundAtomHash {
  std::size_t operator()(const GroundAtom& a) const {
    std::size_t h = std::hash<int>()(a.predicate);
    for (int x : a.args) h = h * 1000003u ^ std::hash<int>()(x);
    return h;
  }
};

struct InitBuilder : boost::static_visitor<void> {
  BuildContext& context;
  std::unordered_set<GroundAtom, GroundAtomHash>& seen;

  InitBuilder(BuildContext& c, std::unordered_set<GroundAtom, GroundAtomHash>& s)
      : context(c), seen(s) {}

  GroundAtom ground(const ast::Atom& atom) const {
    if (atom.predicate.text == "=") context.error(atom, "'=' is not allowed in :init");
    for (const auto& t : atom.terms) {
      if (const auto* v = boost::get<ast::Variable>(&t)) {
        context.error(*v, "variable '" + lower(v->text) + "' in :init");
      }
    }
    const Atom built = build_atom(atom, context);
    const Predicate& predicate = context.task.predicates[built.predicate];
    if (predicate.is_derived) {
      context.error(atom, "derived predicate '" + predicate.name + "' cannot be in :init");
    }
    GroundAtom g;
    g.predicate = built.predicate;
    for (const Term& t : built.args) g.args.push_back(t.index);
    return g;
  }

  void operator()(const ast::Atom& atom) const {
    GroundAtom g = ground(atom);
    if (seen.insert(g).second) context.task.init.push_back(std::move(g));
  }

  // Closed world: a negative initial literal only restates the default, but it is checked.
  void operator()(const ast::NegatedAtom& n) const { ground(n.atom); }

  void operator()(const ast::FunctionInit& f) const {
    const NumericExpression e =
        build_numeric_expression(ast::NumericExpression(f.function), context);
    const auto* value = boost::get<ast::Number>(&f.value);
    if (value == nullptr) context.error(f, "the value of a function in :init must be a number");
    FunctionValue v;
    v.function = e.function;
    for (const Term& t : e.args) {
      if (t.is_variable()) context.error(f, "variable in :init");
      v.args.push_back(t.index);
    }
    v.value = value->value;
    context.task.init_values.push_back(std::move(v));
  }

  void operator()(const ast::TimedInitialLiteral& t) const {
    context.unsupported(t, "timed initial literals are not supported yet");
  }
};

void build_metric(const ast::Metric& metric, BuildContext& context) {
  LiftedTask& task = context.task;
  const auto* f = boost::get<ast::FunctionTerm>(&metric.expression);
  const std::string name = f != nullptr ? lower(f->function.text) : "";
  if (lower(metric.direction) == "minimize" && f != nullptr && f->terms.empty()) {
    if (name == "total-time") {
      task.metric = Metric::kMinimizeTotalTime;
      return;
    }
    if (name == "total-cost") {
      if (context.function_index.count(name) == 0) {
        context.error(f->function, "undefined function 'total-cost'");
      }
      task.metric = Metric::kMinimizeTotalCost;
      task.has_action_costs = true;
      return;
    }
  }
  context.unsupported(metric,
                      "only (:metric minimize (total-cost)) and (total-time) are "
                      "supported");
}

}  // namespace

void build_problem(const ast::Problem& problem, BuildContext& context) {
  LiftedTask& task = context.task;
  context.set_source(problem.source.get());
  context.in_problem = true;
  task.problem_name = lower(problem.name.text);
  const std::string domain = lower(problem.domain.text);
  if (domain != task.domain_name) {
    context.warn(problem.domain, "problem is for domain '" + domain +
                                     "' but the domain file defines '" + task.domain_name + "'");
  }
  for (const auto& r : problem.requirements) {
    for (const auto& name : r.names) context.declare_requirement(name);
  }
  build_objects(problem.objects, false, context);

  std::unordered_set<GroundAtom, GroundAtomHash> seen;
  seen.reserve(problem.init.size());
  const InitBuilder init(context, seen);
  for (const auto& element : problem.init) boost::apply_visitor(init, element);

  if (!problem.goal) {
    SemanticError error(context.where(problem.name),
                        "problem '" + task.problem_name + "' has no :goal");
    throw error;
  }
  context.begin_schema();
  task.goal = build_formula(problem.goal->goal, context);
  if (problem.metric) build_metric(*problem.metric, context);
}

}  // namespace fleetplan::planner::pddl
