// A domain's signature: its name, types, constants and action schemas with their parameters,
// lower-cased - what a user of the planner needs to know of a domain without planning in it
// (the dispatcher's scenario reader checks its action mapping and generates placeholder robots
// from it). The AST stays the front end's: code after the parser reads this instead. It covers
// temporal domains too (durative actions are schemas here), which LiftedTask does not.
#pragma once

#include <string>
#include <vector>

#include "planner/pddl/ast.h"

namespace fleetplan::planner::pddl {

struct DomainSignature {
  struct TypeDeclaration {
    std::string name;
    std::vector<std::string> parents;  // "- t", or the names of an "either"; none: object
  };
  struct Schema {
    std::string name;
    std::vector<std::string> parameters;  // "?to", in order
    bool durative = false;
  };
  std::string name;
  std::vector<TypeDeclaration> types;  // in declaration order
  std::vector<std::string> constants;
  std::vector<Schema> schemas;  // actions, then durative actions
  bool temporal() const;        // some schema is durative
  const Schema* find(const std::string& schema) const;
};

DomainSignature signature(const ast::Domain& domain);
// Whether the domain declares durative actions (signature(domain).temporal(), cheaper).
bool is_temporal(const ast::Domain& domain);
std::string domain_name(const ast::Domain& domain);  // lower-case

// The objects a problem declares (lower-case), in order.
std::vector<std::string> declared_objects(const ast::Problem& problem);

}  // namespace fleetplan::planner::pddl
