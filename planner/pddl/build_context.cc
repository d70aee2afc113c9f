#include "planner/pddl/build_context.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace fleetplan::planner::pddl {

namespace {

// Every requirement of PDDL 3.1 (and the PDDL 1.2 ones still seen), with what each implies.
const std::map<std::string, std::vector<std::string>>& known_requirements() {
  static const std::map<std::string, std::vector<std::string>> known = {
      {":strips", {}},
      {":typing", {}},
      {":negative-preconditions", {}},
      {":disjunctive-preconditions", {}},
      {":equality", {}},
      {":existential-preconditions", {}},
      {":universal-preconditions", {}},
      {":quantified-preconditions", {":existential-preconditions", ":universal-preconditions"}},
      {":conditional-effects", {}},
      {":adl",
       {":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality",
        ":quantified-preconditions", ":existential-preconditions", ":universal-preconditions",
        ":conditional-effects"}},
      {":derived-predicates", {}},
      {":action-costs", {}},
      {":numeric-fluents", {}},
      {":object-fluents", {}},
      {":fluents", {":numeric-fluents", ":object-fluents"}},
      {":durative-actions", {}},
      {":duration-inequalities", {":durative-actions"}},
      {":continuous-effects", {":durative-actions"}},
      {":timed-initial-literals", {":durative-actions"}},
      {":preferences", {}},
      {":constraints", {}},
      // PDDL 1.2 names that old domains still declare; Fast Downward accepts :negation.
      {":negation", {":negative-preconditions"}},
      {":true-negation", {":negative-preconditions"}},
      {":open-world", {}},
      {":expression-evaluation", {}},
      {":domain-axioms", {}},
      {":safety-constraints", {}},
      {":ucpop",
       {":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions",
        ":equality", ":quantified-preconditions", ":existential-preconditions",
        ":universal-preconditions", ":conditional-effects", ":domain-axioms",
        ":safety-constraints"}},
  };
  return known;
}

}  // namespace

BuildContext::BuildContext(LiftedTask& built, const FrontEndOptions& options,
                           std::vector<Diagnostic>* warnings)
    : task(built), options_(options), warnings_(warnings) {}

SourceLocation BuildContext::where(const Node& node) const {
  if (source_ == nullptr) return {};
  return source_->location_of(node);
}

void BuildContext::error(const Node& node, const std::string& message) const {
  throw SemanticError(where(node), message);
}

void BuildContext::unsupported(const Node& node, const std::string& message) const {
  throw UnsupportedFeature(where(node), message);
}

void BuildContext::warn(const Node& node, const std::string& message) {
  if (options_.strict) throw SemanticError(where(node), message + " (strict mode)");
  if (warnings_ != nullptr) warnings_->push_back({where(node), message});
}

void BuildContext::declare_requirement(const ast::Name& name) {
  const std::string requirement = lower(name.text);
  const auto& known = known_requirements();
  const auto it = known.find(requirement);
  if (it == known.end()) error(name, "unknown requirement '" + requirement + "'");
  if (std::find(task.requirements.begin(), task.requirements.end(), requirement) ==
      task.requirements.end()) {
    task.requirements.push_back(requirement);
  }
  declared_.insert(requirement);
  declared_.insert(it->second.begin(), it->second.end());
}

bool BuildContext::declared(const std::string& requirement) const {
  return declared_.count(requirement) > 0;
}

void BuildContext::require(const std::string& requirement, const Node& node) {
  if (declared(requirement) || !warned_.insert(requirement).second) return;
  warn(node, "requirement '" + requirement + "' is used but not declared");
}

void BuildContext::require_any(const std::string& first, const std::string& second,
                               const Node& node) {
  if (declared(second)) return;
  require(first, node);
}

void BuildContext::begin_schema() {
  scope_.clear();
  next_slot_ = 0;
}

std::vector<Variable> BuildContext::declare_variables(
    const std::vector<ast::TypedVariables>& lists) {
  std::vector<Variable> declared;
  for (const auto& list : lists) {
    const std::vector<int> types = resolve_type(list.type, *this);
    for (const auto& v : list.variables) {
      const std::string name = lower(v.text);
      for (const auto& other : declared) {
        if (other.name == name) error(v, "duplicate variable '" + name + "'");
      }
      declared.push_back({name, next_slot_++, types});
    }
  }
  scope_.insert(scope_.end(), declared.begin(), declared.end());
  return declared;
}

Variable BuildContext::declare_variable(const ast::Variable& variable, std::vector<int> types) {
  Variable declared{lower(variable.text), next_slot_++, std::move(types)};
  scope_.push_back(declared);
  return declared;
}

const Variable* BuildContext::find_variable(const std::string& name) const {
  for (auto it = scope_.rbegin(); it != scope_.rend(); ++it) {
    if (it->name == name) return &*it;
  }
  return nullptr;
}

}  // namespace fleetplan::planner::pddl
