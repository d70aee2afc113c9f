// Placeholder robots: the objects a task's problem names for the robot roles of its plan
// (`mobile_1`), generated from the fleet's robot types (docs/end-to-end.md, "Placeholder
// robots"). The scenario reader decides which placeholders a scenario gets (one per domain robot
// type the fleet has, unless pddl.placeholders says otherwise); this file turns them into PDDL
// text - objects, and init facts from per-type templates - and adds that text to a problem.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "planner/pddl/signature.h"

namespace fleetplan::dispatcher {

// A domain's :types as type -> its parent types (lower-case); `object` is the implicit root.
class TypeTree {
 public:
  TypeTree() = default;
  explicit TypeTree(const planner::pddl::DomainSignature& domain);
  bool has(const std::string& type) const;
  // Reflexive: every type is a subtype of itself; every type is a subtype of `object`.
  bool is_subtype(const std::string& type, const std::string& ancestor) const;
  // `type` and its ancestors, most general first (without `object`).
  std::vector<std::string> lineage(const std::string& type) const;
  // The declared types that are subtypes of one of `roots`, in declaration order.
  std::vector<std::string> subtypes_of(const std::vector<std::string>& roots) const;

 private:
  std::vector<std::string> types_;  // declaration order
  std::map<std::string, std::vector<std::string>> parents_;
};

struct Placeholder {
  std::string name;  // <type>_<k>, k from 1
  std::string type;  // a domain robot type
};

struct PlaceholderSet {
  std::vector<Placeholder> robots;
  // pddl.placeholder_init: domain type -> facts, `{name}` standing for the placeholder; a
  // placeholder gets the templates of its type and of the type's ancestors.
  std::map<std::string, std::string> init;
  bool problems = false;  // pddl.placeholder_problems: problem files get them too
};

// `count` placeholders of each type, in the order given: mobile_1, mobile_2, manipulator_1.
std::vector<Placeholder> make_placeholders(
    const std::vector<std::pair<std::string, int>>& count_by_type);

// The PDDL text of the placeholders not in `declared`: objects ("mobile_1 mobile_2 - mobile")
// and init facts (the templates with {name} substituted).
struct PlaceholderText {
  std::string objects;
  std::string init;
  bool empty() const { return objects.empty() && init.empty(); }
};
PlaceholderText placeholder_text(const PlaceholderSet& set, const TypeTree& types,
                                 const std::set<std::string>& declared);

// One template with {name} substituted.
std::string expand_template(const std::string& text, const std::string& name);

// The problem with the text added at the start of its (:objects and (:init sections (an
// (:objects section is created before (:init when there is none); comments are skipped, and
// nothing else moves to another line, so diagnostics keep their line numbers. Returns the text
// unchanged if it has no (:init section (the planner reports that problem).
std::string add_to_problem(const std::string& problem, const PlaceholderText& text);

// The object names a problem declares (lower-case); empty if it does not parse.
std::set<std::string> declared_objects(const std::string& problem_text);

}  // namespace fleetplan::dispatcher
