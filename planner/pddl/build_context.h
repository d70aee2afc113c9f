// What the semantic pass (build_*.cc) shares while it turns the AST into a LiftedTask: the task
// being built, name tables, the variable scope stack, the requirements and the warnings.
//
// Each build_* file is a free function over one section's AST and this context (Loki's
// per-section layout). Every error names the node it is about, so messages carry the position.
#pragma once

#include <boost/spirit/home/x3/support/ast/position_tagged.hpp>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "planner/lifted_task.h"
#include "planner/pddl/ast.h"
#include "planner/pddl/front_end.h"
#include "planner/pddl/source_text.h"

namespace fleetplan::planner::pddl {

using Node = boost::spirit::x3::position_tagged;


class BuildContext {
 public:
  BuildContext(LiftedTask& task, const FrontEndOptions& options, std::vector<Diagnostic>* warnings);

  LiftedTask& task;

  // The file whose nodes are being built (domain, then problem).
  void set_source(const SourceText* source) { source_ = source; }
  SourceLocation where(const Node& node) const;

  [[noreturn]] void error(const Node& node, const std::string& message) const;
  [[noreturn]] void unsupported(const Node& node, const std::string& message) const;
  // A warning, or a SemanticError when strict.
  void warn(const Node& node, const std::string& message);

  // Requirements: declare (SemanticError for an unknown one), then check uses against them.
  void declare_requirement(const ast::Name& name);
  // Warns (once per requirement) when `requirement` is used at `node` but not declared,
  // neither directly nor through one that implies it (:adl implies :typing, ...).
  void require(const std::string& requirement, const Node& node);
  // Either requirement will do (e.g. :action-costs or :numeric-fluents for total-cost).
  void require_any(const std::string& first, const std::string& second, const Node& node);
  bool declared(const std::string& requirement) const;

  // Name tables (lower-case name -> index in the task).
  std::unordered_map<std::string, int> type_index;
  std::unordered_map<std::string, int> object_index;
  std::unordered_map<std::string, int> predicate_index;
  std::unordered_map<std::string, int> function_index;
  std::unordered_map<std::string, int> action_index;

  // Variable scopes. A schema (action, axiom) starts with begin_schema(); every declared
  // variable gets the next slot, so sibling quantifiers never share a slot.
  void begin_schema();
  int num_slots() const { return next_slot_; }
  std::size_t scope_mark() const { return scope_.size(); }
  void pop_scope(std::size_t mark) { scope_.resize(mark); }
  // Declares the variables of a typed list in a new scope level; duplicates within the list
  // are errors. Returns them with their slots.
  std::vector<Variable> declare_variables(const std::vector<ast::TypedVariables>& lists);
  // Declares one variable with given types (for :derived heads that inherit the predicate's).
  Variable declare_variable(const ast::Variable& variable, std::vector<int> types);
  const Variable* find_variable(const std::string& name) const;

  // True while building the problem: names then refer to objects, not just constants.
  bool in_problem = false;

 private:
  const FrontEndOptions& options_;
  std::vector<Diagnostic>* warnings_;
  const SourceText* source_ = nullptr;
  std::set<std::string> declared_;  // with everything the declared ones imply
  std::set<std::string> warned_;    // requirements already warned about
  std::vector<Variable> scope_;     // innermost last
  int next_slot_ = 0;
};

// build_types.cc
void build_types(const std::vector<ast::TypedNames>& types, BuildContext& context);
// The union of types a type annotation names; {object} when absent.
std::vector<int> resolve_type(const boost::optional<ast::Type>& type, BuildContext& context);
// Constants (domain) or objects (problem), appended to task.objects.
void build_objects(const std::vector<ast::TypedNames>& objects, bool are_constants,
                   BuildContext& context);

// build_formula.cc
Term build_term(const ast::Term& term, BuildContext& context);
Atom build_atom(const ast::Atom& atom, BuildContext& context);
Formula build_formula(const ast::Formula& formula, BuildContext& context);
NumericExpression build_numeric_expression(const ast::NumericExpression& expression,
                                           BuildContext& context);

// build_effects.cc: flattens the effect into action.effects and action.cost.
void build_effects(const ast::Effect& effect, Action& action, BuildContext& context);

// build_domain.cc
void build_domain(const ast::Domain& domain, BuildContext& context);
// build_problem.cc
void build_problem(const ast::Problem& problem, BuildContext& context);

}  // namespace fleetplan::planner::pddl
