#include "planner/pddl/signature.h"

#include "planner/lifted_task.h"

#include <algorithm>
#include <cctype>

namespace fleetplan::planner::pddl {

namespace {

template <typename Schema>
DomainSignature::Schema schema_of(const Schema& schema, bool durative) {
  DomainSignature::Schema out;
  out.name = lower(schema.name.text);
  out.durative = durative;
  for (const auto& group : schema.parameters) {
    for (const auto& variable : group.variables) out.parameters.push_back(lower(variable.text));
  }
  return out;
}

}  // namespace

bool DomainSignature::temporal() const {
  return std::any_of(schemas.begin(), schemas.end(), [](const Schema& s) { return s.durative; });
}

const DomainSignature::Schema* DomainSignature::find(const std::string& schema) const {
  for (const Schema& s : schemas) {
    if (s.name == schema) return &s;
  }
  return nullptr;
}

DomainSignature signature(const ast::Domain& domain) {
  DomainSignature out;
  out.name = lower(domain.name.text);
  for (const auto& group : domain.types) {
    std::vector<std::string> parents;
    if (group.type) {
      for (const auto& parent : group.type->names) parents.push_back(lower(parent.text));
    }
    for (const auto& name : group.names) out.types.push_back({lower(name.text), parents});
  }
  for (const auto& group : domain.constants) {
    for (const auto& name : group.names) out.constants.push_back(lower(name.text));
  }
  for (const auto& action : domain.actions) out.schemas.push_back(schema_of(action, false));
  for (const auto& action : domain.durative_actions) out.schemas.push_back(schema_of(action, true));
  return out;
}

bool is_temporal(const ast::Domain& domain) { return !domain.durative_actions.empty(); }

std::string domain_name(const ast::Domain& domain) { return lower(domain.name.text); }

std::vector<std::string> declared_objects(const ast::Problem& problem) {
  std::vector<std::string> out;
  for (const auto& group : problem.objects) {
    for (const auto& name : group.names) out.push_back(lower(name.text));
  }
  return out;
}

}  // namespace fleetplan::planner::pddl
