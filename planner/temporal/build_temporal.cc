// build_temporal_task: AST -> snap-compiled LiftedTemporalTask (see temporal_task.h).
//
// The classical semantic pass (planner/pddl/build_*.cc) does all the name resolution and
// checking; this file only takes the durative actions and timed initial literals out of the
// AST, splits the timed conditions and effects by when they apply, and hands each part to the
// same builders.
#include <algorithm>
#include <boost/variant/get.hpp>
#include <set>
#include <string>

#include "planner/pddl/build_context.h"
#include "planner/pddl/front_end.h"
#include "planner/temporal/temporal_task.h"

namespace fleetplan::planner::temporal {

namespace ast = pddl::ast;
namespace x3 = boost::spirit::x3;

namespace {

struct SplitCondition {
  std::vector<ast::Formula> at_start, over_all, at_end;
};

void split_condition(const ast::Formula& f, SplitCondition& out, pddl::BuildContext& context) {
  if (const auto* c = boost::get<x3::forward_ast<ast::Connective>>(&f)) {
    const ast::Connective& connective = c->get();
    const std::string keyword = planner::lower(connective.keyword);
    if (keyword == "and" || keyword.empty()) {
      for (const auto& child : connective.children) split_condition(child, out, context);
      return;
    }
    context.unsupported(connective,
                        "a durative action's condition must be a conjunction of "
                        "(at start ...), (over all ...) and (at end ...)");
  }
  if (const auto* t = boost::get<x3::forward_ast<ast::TimedFormula>>(&f)) {
    const ast::TimedFormula& timed = t->get();
    const std::string when = planner::lower(timed.when);
    if (when == "at start") {
      out.at_start.push_back(timed.body);
    } else if (when == "at end") {
      out.at_end.push_back(timed.body);
    } else {
      out.over_all.push_back(timed.body);
    }
    return;
  }
  if (const auto* atom = boost::get<ast::Atom>(&f)) {
    context.error(*atom, "a durative action's condition needs (at start|over all|at end ...)");
  }
  context.unsupported(ast::Atom{}, "unsupported condition in a durative action");
}

struct SplitEffect {
  std::vector<ast::Effect> at_start, at_end;
};

void split_effect(const ast::Effect& e, SplitEffect& out, pddl::BuildContext& context) {
  if (const auto* a = boost::get<x3::forward_ast<ast::AndEffect>>(&e)) {
    for (const auto& child : a->get().children) split_effect(child, out, context);
    return;
  }
  if (const auto* t = boost::get<x3::forward_ast<ast::TimedEffect>>(&e)) {
    const ast::TimedEffect& timed = t->get();
    if (boost::get<ast::NumericEffect>(&timed.body) != nullptr) {
      context.unsupported(boost::get<ast::NumericEffect>(timed.body),
                          "numeric effects of durative actions are not supported yet");
    }
    (planner::lower(timed.when) == "at start" ? out.at_start : out.at_end).push_back(timed.body);
    return;
  }
  if (const auto* n = boost::get<ast::NumericEffect>(&e)) {
    context.unsupported(*n, "continuous or numeric effects are not supported yet");
  }
  context.unsupported(ast::Atom{},
                      "a durative action's effect must be a conjunction of (at start|at end ...); "
                      "quantified or conditional timed effects are not supported yet");
}

ast::Formula conjunction(std::vector<ast::Formula> parts) {
  ast::Connective c;
  c.keyword = "and";
  c.children = std::move(parts);
  return ast::Formula(x3::forward_ast<ast::Connective>(std::move(c)));
}

ast::Effect conjunction(std::vector<ast::Effect> parts) {
  ast::AndEffect a;
  a.keyword = "and";
  a.children = std::move(parts);
  return ast::Effect(x3::forward_ast<ast::AndEffect>(std::move(a)));
}

bool is_duration_variable(const ast::NumericExpression& e) {
  const auto* v = boost::get<ast::Variable>(&e);
  return v != nullptr && planner::lower(v->text) == "?duration";
}

// `(= ?duration e)`, `(<= ?duration e)`, `(>= ?duration e)`, conjoined or timed.
void build_duration(const ast::Formula& f, DurativeSchema& schema, pddl::BuildContext& context) {
  if (const auto* c = boost::get<x3::forward_ast<ast::Connective>>(&f)) {
    const std::string keyword = planner::lower(c->get().keyword);
    if (keyword != "and" && !keyword.empty()) {
      context.unsupported(c->get(), "duration constraints must be a conjunction");
    }
    for (const auto& child : c->get().children) build_duration(child, schema, context);
    return;
  }
  if (const auto* t = boost::get<x3::forward_ast<ast::TimedFormula>>(&f)) {
    build_duration(t->get().body, schema, context);
    return;
  }
  const auto* comparison = boost::get<x3::forward_ast<ast::Comparison>>(&f);
  if (comparison == nullptr) {
    context.unsupported(ast::Atom{}, "unsupported duration constraint");
  }
  const ast::Comparison& cmp = comparison->get();
  std::string op = cmp.op;
  const ast::NumericExpression* bound = &cmp.rhs;
  if (!is_duration_variable(cmp.lhs)) {
    if (!is_duration_variable(cmp.rhs)) {
      context.unsupported(cmp, "a duration constraint compares ?duration with an expression");
    }
    bound = &cmp.lhs;
    // (<= e ?duration) is (>= ?duration e).
    if (op == "<=" || op == "<")
      op = op == "<=" ? ">=" : ">";
    else if (op == ">=" || op == ">")
      op = op == ">=" ? "<=" : "<";
  }
  const NumericExpression value = pddl::build_numeric_expression(*bound, context);
  // Strict bounds are treated as non-strict: plans are printed with millisecond precision.
  if (op == "=" || op == ">=" || op == ">") schema.min_duration = value;
  if (op == "=" || op == "<=" || op == "<") schema.max_duration = value;
}

void build_durative(const ast::DurativeAction& a, LiftedTemporalTask& out,
                    pddl::BuildContext& context) {
  LiftedTask& task = context.task;
  DurativeSchema schema;
  schema.name = planner::lower(a.name.text);
  context.require(":durative-actions", a);
  if (context.action_index.count(schema.name) != 0) {
    context.error(a.name, "duplicate action '" + schema.name + "'");
  }

  context.begin_schema();
  Action start, end;
  start.name = schema.name + "-start";
  end.name = schema.name + "-end";
  start.where = end.where = context.where(a);
  start.parameters = end.parameters = context.declare_variables(a.parameters);

  // The bookkeeping predicate, typed as the parameters so the grounder's types match.
  Predicate running;
  running.name = "running-" + schema.name;
  running.parameters = start.parameters;
  const int running_index = static_cast<int>(task.predicates.size());
  context.predicate_index.emplace(running.name, running_index);
  task.predicates.push_back(running);
  Atom running_atom;
  running_atom.predicate = running_index;
  for (const Variable& v : start.parameters) running_atom.args.push_back(Term::variable(v.slot));

  build_duration(a.duration, schema, context);

  SplitCondition condition;
  if (a.condition) split_condition(*a.condition, condition, context);
  start.precondition = pddl::build_formula(conjunction(condition.at_start), context);
  schema.over_all = pddl::build_formula(conjunction(condition.over_all), context);
  Formula running_formula;
  running_formula.kind = Formula::Kind::kAtom;
  running_formula.atom = running_atom;
  end.precondition.kind = Formula::Kind::kAnd;
  end.precondition.children = {running_formula, schema.over_all,
                               pddl::build_formula(conjunction(condition.at_end), context)};

  SplitEffect effect;
  if (a.effect) split_effect(*a.effect, effect, context);
  if (!effect.at_start.empty()) pddl::build_effects(conjunction(effect.at_start), start, context);
  if (!effect.at_end.empty()) pddl::build_effects(conjunction(effect.at_end), end, context);
  start.effects.push_back({{}, Formula::truth(), running_atom, false});
  end.effects.push_back({{}, Formula::truth(), running_atom, true});
  start.num_variables = end.num_variables = context.num_slots();

  const int index = static_cast<int>(out.durative.size());
  schema.start_action = static_cast<int>(task.actions.size());
  context.action_index.emplace(start.name, schema.start_action);
  task.actions.push_back(std::move(start));
  out.role.push_back(LiftedTemporalTask::Role::kStart);
  out.schema_of_action.push_back(index);
  schema.end_action = static_cast<int>(task.actions.size());
  context.action_index.emplace(end.name, schema.end_action);
  task.actions.push_back(std::move(end));
  out.role.push_back(LiftedTemporalTask::Role::kEnd);
  out.schema_of_action.push_back(index);
  out.durative.push_back(std::move(schema));
}

void build_timed_literal(const ast::TimedInitialLiteral& til, LiftedTemporalTask& out,
                         pddl::BuildContext& context) {
  context.require(":timed-initial-literals", til);
  LiftedTask& task = context.task;
  LiftedTimedLiteral literal;
  literal.time = til.time.value;
  const ast::Atom* atom = boost::get<ast::Atom>(&til.literal);
  if (atom == nullptr) {
    literal.negated = true;
    atom = &boost::get<ast::NegatedAtom>(til.literal).atom;
  }
  const Atom built = pddl::build_atom(*atom, context);
  literal.atom.predicate = built.predicate;
  for (const Term& t : built.args) {
    if (t.is_variable()) context.error(*atom, "variable in a timed initial literal");
    literal.atom.args.push_back(t.index);
  }
  Action action;
  action.name = "timed-literal-" + std::to_string(out.timed_literals.size());
  action.precondition = Formula::truth();
  action.effects.push_back({{}, Formula::truth(), built, literal.negated});
  literal.action = static_cast<int>(task.actions.size());
  task.actions.push_back(std::move(action));
  out.role.push_back(LiftedTemporalTask::Role::kTimedLiteral);
  out.schema_of_action.push_back(-1);
  out.timed_literals.push_back(std::move(literal));
}

// Conjuncts of an over-all condition that no effect can change: atoms of static predicates,
// equalities, and their negations.
void static_conjuncts(const Formula& f, const std::vector<bool>& is_fluent,
                      std::vector<Formula>& out) {
  if (f.kind == Formula::Kind::kAnd) {
    for (const Formula& child : f.children) static_conjuncts(child, is_fluent, out);
    return;
  }
  const Formula& body = f.kind == Formula::Kind::kNot ? f.children.front() : f;
  const bool is_static = body.kind == Formula::Kind::kEquals ||
                         (body.kind == Formula::Kind::kAtom && !is_fluent[body.atom.predicate]);
  if (is_static) out.push_back(f);
}

// A static over-all condition holds at the start exactly when it holds over the interval, so it
// joins the start snap's precondition too. Without it the grounder instantiates the start (and
// its running-* atom) for every argument combination the at-start conditions allow: in Sokoban,
// whose adjacency (MOVE-DIR) sits only in over-all conditions, that is every triple of cells.
void add_static_invariants_to_starts(LiftedTemporalTask& out) {
  LiftedTask& task = out.task;
  std::vector<bool> is_fluent(task.predicates.size(), false);
  for (std::size_t p = 0; p < task.predicates.size(); ++p) {
    is_fluent[p] = task.predicates[p].is_derived;  // axioms change them
  }
  for (const Action& action : task.actions) {
    for (const Effect& e : action.effects) is_fluent[e.atom.predicate] = true;
  }
  for (const DurativeSchema& schema : out.durative) {
    std::vector<Formula> extra;
    static_conjuncts(schema.over_all, is_fluent, extra);
    if (extra.empty()) continue;
    Formula& pre = task.actions[schema.start_action].precondition;
    Formula conjunction;
    conjunction.kind = Formula::Kind::kAnd;
    conjunction.children.push_back(std::move(pre));
    for (Formula& f : extra) conjunction.children.push_back(std::move(f));
    pre = std::move(conjunction);
  }
}

// An object declared again with another type (temporal-machine-shop: `kiln0 - kiln8` and
// `kiln0 - kiln20`). VAL and OPTIC read it as one object of both types; the LiftedTask has one
// type per object, so the later declarations leave the problem here and the object joins the
// other types' objects_of_type (what the grounder and the validators enumerate and check).
struct Redeclared {
  ast::Name name;    // a copy: its position tag still points into the problem file
  std::string type;  // lower-case; "object" when untyped
};

std::vector<Redeclared> drop_redeclared_objects(ast::Problem& problem) {
  std::vector<Redeclared> out;
  std::set<std::string> seen;
  for (ast::TypedNames& group : problem.objects) {
    const std::string type = group.type && !group.type->names.empty()
                                 ? planner::lower(group.type->names.front().text)
                                 : "object";
    std::vector<ast::Name> kept;
    for (const ast::Name& n : group.names) {
      if (seen.insert(planner::lower(n.text)).second) {
        kept.push_back(n);
      } else {
        out.push_back({n, type});
      }
    }
    group.names = std::move(kept);
  }
  std::erase_if(problem.objects, [](const ast::TypedNames& g) { return g.names.empty(); });
  return out;
}

void add_redeclared_types(const std::vector<Redeclared>& redeclared, pddl::BuildContext& context) {
  LiftedTask& task = context.task;
  for (const Redeclared& r : redeclared) {
    const std::string name = planner::lower(r.name.text);
    const int object = task.find_object(name);
    const int type = task.find_type(r.type);
    if (object < 0 || type < 0) context.error(r.name, "undefined type '" + r.type + "'");
    if (task.objects[object].is_constant || task.is_subtype(task.objects[object].type, type)) {
      context.error(r.name, "duplicate object '" + name + "'");
    }
    context.warn(r.name, "object '" + name + "' declared again, with type " + r.type +
                             ": it is of both types " + task.types[task.objects[object].type].name +
                             " and " + r.type + ", as VAL and OPTIC read it");
    for (int t = type; t >= 0; t = task.types[t].parent) {
      auto& members = task.objects_of_type[t];
      const auto at = std::lower_bound(members.begin(), members.end(), object);
      if (at == members.end() || *at != object) members.insert(at, object);
    }
  }
}

}  // namespace

LiftedTemporalTask build_temporal_task(const ast::Domain& domain, const ast::Problem& problem,
                                       std::vector<Diagnostic>* warnings) {
  LiftedTemporalTask out;
  const pddl::FrontEndOptions options;
  pddl::BuildContext context(out.task, options, warnings);

  ast::Domain classical = domain;
  classical.durative_actions.clear();
  pddl::build_domain(classical, context);
  out.role.assign(out.task.actions.size(), LiftedTemporalTask::Role::kInstant);
  out.schema_of_action.assign(out.task.actions.size(), -1);
  for (const auto& a : domain.durative_actions) build_durative(a, out, context);

  ast::Problem untimed = problem;
  const std::vector<Redeclared> redeclared = drop_redeclared_objects(untimed);
  untimed.init.clear();
  std::vector<const ast::TimedInitialLiteral*> timed;
  for (const auto& element : problem.init) {
    if (const auto* til = boost::get<ast::TimedInitialLiteral>(&element)) {
      timed.push_back(til);
    } else {
      untimed.init.push_back(element);
    }
  }
  pddl::build_problem(untimed, context);
  for (const auto* til : timed) build_timed_literal(*til, out, context);
  add_static_invariants_to_starts(out);
  out.task.index_objects_by_type();
  add_redeclared_types(redeclared, context);
  return out;
}

LiftedTemporalTask load_temporal_task(const std::string& domain_file,
                                      const std::string& problem_file,
                                      std::vector<Diagnostic>* warnings) {
  const ast::Domain domain = pddl::parse_domain(read_text_file(domain_file), domain_file);
  const ast::Problem problem = pddl::parse_problem(read_text_file(problem_file), problem_file);
  return build_temporal_task(domain, problem, warnings);
}

}  // namespace fleetplan::planner::temporal
