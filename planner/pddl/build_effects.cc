// Effects: nested and/forall/when collapse into LiftedTask's flat (forall vars, condition,
// literal) list, and (increase (total-cost) e) effects into the action's cost.
#include <boost/variant/static_visitor.hpp>

#include "planner/pddl/build_context.h"

namespace fleetplan::planner::pddl {

namespace {

// The forall variables and when conditions around the effect being flattened.
struct Surroundings {
  std::vector<Variable> variables;
  Formula condition;  // kTrue when unconditional
};

Formula conjoin(const Formula& a, Formula b) {
  if (a.kind == Formula::Kind::kTrue) return b;
  if (b.kind == Formula::Kind::kTrue) return a;
  Formula f;
  f.kind = Formula::Kind::kAnd;
  f.where = b.where;
  f.children = {a, std::move(b)};
  return f;
}

// total-cost may only be increased: reading it in a cost would make costs state-dependent.
void check_static(const NumericExpression& e, const BuildContext& context, const Node& node) {
  if (e.kind == NumericExpression::Kind::kFunction &&
      context.task.functions[e.function].name == "total-cost") {
    context.error(node, "total-cost cannot be used inside a cost expression");
  }
  for (const auto& child : e.children) check_static(child, context, node);
}

struct EffectFlattener : boost::static_visitor<void> {
  Action& action;
  BuildContext& context;
  const Surroundings& around;

  EffectFlattener(Action& a, BuildContext& c, const Surroundings& s)
      : action(a), context(c), around(s) {}

  void add_literal(const ast::Atom& atom, bool negated) const {
    Atom built = build_atom(atom, context);
    const Predicate& predicate = context.task.predicates[built.predicate];
    if (predicate.is_derived) {
      context.error(atom, "derived predicate '" + predicate.name + "' cannot be an effect");
    }
    action.effects.push_back({around.variables, around.condition, std::move(built), negated});
  }

  void operator()(const ast::Atom& atom) const {
    if (atom.predicate.text == "=") context.error(atom, "'=' cannot be an effect");
    add_literal(atom, false);
  }

  void operator()(const ast::NegatedAtom& n) const {
    if (n.atom.predicate.text == "=") context.error(n, "'=' cannot be an effect");
    add_literal(n.atom, true);
  }

  void operator()(const ast::AndEffect& a) const {
    for (const auto& child : a.children) boost::apply_visitor(*this, child);
  }

  void operator()(const ast::ForallEffect& f) const {
    context.require(":conditional-effects", f);
    const std::size_t mark = context.scope_mark();
    Surroundings inner = around;
    const std::vector<Variable> declared = context.declare_variables(f.variables);
    inner.variables.insert(inner.variables.end(), declared.begin(), declared.end());
    boost::apply_visitor(EffectFlattener(action, context, inner), f.body);
    context.pop_scope(mark);
  }

  void operator()(const ast::WhenEffect& w) const {
    context.require(":conditional-effects", w);
    Surroundings inner = around;
    inner.condition = conjoin(around.condition, build_formula(w.condition, context));
    boost::apply_visitor(EffectFlattener(action, context, inner), w.body);
  }

  void operator()(const ast::NumericEffect& n) const {
    const std::string op = lower(n.op);
    const std::string target = lower(n.target.function.text);
    if (target != "total-cost") {
      context.unsupported(n,
                          "numeric effects are not supported yet (only (increase (total-cost) "
                          "...) is)");
    }
    context.require_any(":action-costs", ":numeric-fluents", n);
    if (op != "increase") context.unsupported(n, "'" + op + "' of total-cost is not supported");
    if (!n.target.terms.empty() || context.function_index.count(target) == 0) {
      // Let the expression builder report the undefined function or wrong arity.
      build_numeric_expression(ast::NumericExpression(n.target), context);
    }
    if (!around.variables.empty() || around.condition.kind != Formula::Kind::kTrue) {
      context.unsupported(n, "conditional or quantified action costs are not supported");
    }
    NumericExpression cost = build_numeric_expression(n.value, context);
    check_static(cost, context, n);
    if (action.cost) {
      NumericExpression sum;
      sum.kind = NumericExpression::Kind::kAdd;
      sum.children = {std::move(*action.cost), std::move(cost)};
      action.cost = std::move(sum);
    } else {
      action.cost = std::move(cost);
    }
  }

  void operator()(const ast::TimedEffect& t) const {
    context.error(t, "'" + t.when + "' is only allowed in a durative action");
  }
};

}  // namespace

void build_effects(const ast::Effect& effect, Action& action, BuildContext& context) {
  const Surroundings none;
  boost::apply_visitor(EffectFlattener(action, context, none), effect);
}

}  // namespace fleetplan::planner::pddl
