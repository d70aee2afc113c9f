// Terms, atoms, goal descriptions and numeric expressions.
#include <boost/variant/static_visitor.hpp>
#include <string>

#include "planner/pddl/build_context.h"

namespace fleetplan::planner::pddl {

namespace {

std::string type_name(const LiftedTask& task, const std::vector<int>& types) {
  if (types.size() == 1) return task.types[types.front()].name;
  std::string s = "(either";
  for (int t : types) s += " " + task.types[t].name;
  return s + ")";
}

struct FormulaBuilder : boost::static_visitor<Formula> {
  BuildContext& context;
  explicit FormulaBuilder(BuildContext& c) : context(c) {}

  Formula make(Formula::Kind kind, const Node& node) const {
    Formula f;
    f.kind = kind;
    f.where = context.where(node);
    return f;
  }

  Formula operator()(const ast::Atom& atom) const {
    if (atom.predicate.text == "=") {
      context.require(":equality", atom);
      Formula f = make(Formula::Kind::kEquals, atom);
      for (const auto& t : atom.terms) f.terms.push_back(build_term(t, context));
      return f;
    }
    Formula f = make(Formula::Kind::kAtom, atom);
    f.atom = build_atom(atom, context);
    return f;
  }

  Formula operator()(const ast::Connective& c) const {
    const std::string keyword = lower(c.keyword);
    if (keyword.empty()) return make(Formula::Kind::kTrue, c);  // `()`
    if (keyword == "and" && c.children.empty()) return make(Formula::Kind::kTrue, c);
    if (keyword == "or" && c.children.empty()) return make(Formula::Kind::kFalse, c);
    Formula f = make(keyword == "and"   ? Formula::Kind::kAnd
                     : keyword == "or"  ? Formula::Kind::kOr
                     : keyword == "not" ? Formula::Kind::kNot
                                        : Formula::Kind::kImply,
                     c);
    if (keyword == "or" || keyword == "imply") context.require(":disjunctive-preconditions", c);
    for (const auto& child : c.children) {
      f.children.push_back(boost::apply_visitor(*this, child));
    }
    // (not (= a b)) only needs :equality.
    if (keyword == "not" && f.children.front().kind != Formula::Kind::kEquals) {
      context.require(":negative-preconditions", c);
    }
    return f;
  }

  Formula operator()(const ast::Quantified& q) const {
    const bool exists = lower(q.keyword) == "exists";
    context.require(exists ? ":existential-preconditions" : ":universal-preconditions", q);
    Formula f = make(exists ? Formula::Kind::kExists : Formula::Kind::kForall, q);
    const std::size_t mark = context.scope_mark();
    f.variables = context.declare_variables(q.variables);
    f.children.push_back(boost::apply_visitor(*this, q.body));
    context.pop_scope(mark);
    return f;
  }

  Formula operator()(const ast::Comparison& c) const {
    context.unsupported(c, "numeric conditions are not supported yet");
  }

  Formula operator()(const ast::TimedFormula& t) const {
    context.error(t, "'" + t.when + "' is only allowed in a durative action");
  }
};

struct NumericBuilder : boost::static_visitor<NumericExpression> {
  BuildContext& context;
  explicit NumericBuilder(BuildContext& c) : context(c) {}

  NumericExpression operator()(const ast::Number& n) const {
    NumericExpression e;
    e.kind = NumericExpression::Kind::kConstant;
    e.value = n.value;
    return e;
  }

  NumericExpression operator()(const ast::FunctionTerm& f) const {
    const std::string name = lower(f.function.text);
    const auto it = context.function_index.find(name);
    if (it == context.function_index.end()) {
      context.error(f.function, "undefined function '" + name + "'");
    }
    const Function& function = context.task.functions[it->second];
    if (function.parameters.size() != f.terms.size()) {
      context.error(f, "function '" + name + "' takes " +
                           std::to_string(function.parameters.size()) + " arguments, got " +
                           std::to_string(f.terms.size()));
    }
    NumericExpression e;
    e.kind = NumericExpression::Kind::kFunction;
    e.function = it->second;
    for (const auto& t : f.terms) e.args.push_back(build_term(t, context));
    return e;
  }

  NumericExpression operator()(const ast::Variable& v) const {
    context.unsupported(v, "variables in numeric expressions ('" + lower(v.text) +
                               "') are only meaningful in durative actions");
  }

  NumericExpression operator()(const ast::ArithmeticExpression& a) const {
    NumericExpression e;
    const std::size_t n = a.operands.size();
    if (a.op == "-" && n == 1) {
      e.kind = NumericExpression::Kind::kNegate;
    } else if ((a.op == "+" || a.op == "*") && n >= 2) {
      e.kind = a.op == "+" ? NumericExpression::Kind::kAdd : NumericExpression::Kind::kMultiply;
    } else if ((a.op == "-" || a.op == "/") && n == 2) {
      e.kind = a.op == "-" ? NumericExpression::Kind::kSubtract : NumericExpression::Kind::kDivide;
    } else {
      context.error(a, "wrong number of operands for '" + a.op + "': " + std::to_string(n));
    }
    for (const auto& operand : a.operands)
      e.children.push_back(boost::apply_visitor(*this, operand));
    return e;
  }
};

}  // namespace

Term build_term(const ast::Term& term, BuildContext& context) {
  if (const auto* v = boost::get<ast::Variable>(&term)) {
    const std::string name = lower(v->text);
    const Variable* variable = context.find_variable(name);
    if (variable == nullptr) context.error(*v, "variable '" + name + "' is not in scope");
    return Term::variable(variable->slot);
  }
  const auto& n = boost::get<ast::Name>(term);
  const std::string name = lower(n.text);
  const auto it = context.object_index.find(name);
  if (it == context.object_index.end()) {
    context.error(
        n, std::string(context.in_problem ? "undefined object '" : "undefined constant '") + name +
               "'");
  }
  return Term::object(it->second);
}

Atom build_atom(const ast::Atom& atom, BuildContext& context) {
  const std::string name = lower(atom.predicate.text);
  if (name == "=") context.error(atom, "'=' is not allowed here");
  const auto it = context.predicate_index.find(name);
  if (it == context.predicate_index.end()) {
    context.error(atom.predicate, "undefined predicate '" + name + "'");
  }
  const Predicate& predicate = context.task.predicates[it->second];
  if (predicate.parameters.size() != atom.terms.size()) {
    context.error(atom, "predicate '" + name + "' takes " +
                            std::to_string(predicate.parameters.size()) + " arguments, got " +
                            std::to_string(atom.terms.size()));
  }
  Atom result;
  result.predicate = it->second;
  for (std::size_t i = 0; i < atom.terms.size(); ++i) {
    const Term term = build_term(atom.terms[i], context);
    const std::vector<int>& types = predicate.parameters[i].types;
    if (!term.is_variable() && !context.task.fits(term.index, types)) {
      const Object& object = context.task.objects[term.index];
      context.error(boost::get<ast::Name>(atom.terms[i]),
                    "object '" + object.name + "' of type '" +
                        context.task.types[object.type].name + "' does not fit argument " +
                        std::to_string(i + 1) + " of '" + name + "' (type '" +
                        type_name(context.task, types) + "')");
    }
    result.args.push_back(term);
  }
  return result;
}

Formula build_formula(const ast::Formula& formula, BuildContext& context) {
  return boost::apply_visitor(FormulaBuilder(context), formula);
}

NumericExpression build_numeric_expression(const ast::NumericExpression& expression,
                                           BuildContext& context) {
  return boost::apply_visitor(NumericBuilder(context), expression);
}

}  // namespace fleetplan::planner::pddl
