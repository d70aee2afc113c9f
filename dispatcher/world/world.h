// The world a planning scenario's tasks share (docs/world.md): the objects and facts of
// pddl.objects / pddl.init, changed by the effects of each plan step when its action finishes.
// Later tasks are planned from it, and a run's executed steps are checked against it
// (execution_check.h).
//
// A state keeps two kinds of facts apart:
// - shared facts, which name no placeholder robot: where the tray is, whether a door is open.
//   Every task sees them; a task given as a goal is planned from them as they are at its release;
// - each task's own facts about placeholder robots ((robot_at mobile_1 dock)). A plan's
//   placeholders are abstract roles, bound to physical robots only by the dispatcher, so the
//   mobile_1 of one task is not the mobile_1 of the next: every task starts with the
//   placeholders' initial facts, and its steps change its own copy of them.
//
// Steps are applied with the plan validator's lifted semantics (planner/validate), not with the
// grounder's tables, so that the world is also an independent check of the planner. A World is
// not thread-safe (its evaluator has caches): one per thread.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "planner/errors.h"
#include "planner/lifted_task.h"
#include "planner/pddl/ast.h"
#include "planner/validate/world_state.h"

namespace fleetplan::planner {
class FormulaEvaluator;
class AxiomStateView;
}  // namespace fleetplan::planner

namespace fleetplan::dispatcher {

// A step that does not fit the world: an unknown action or object, a wrong arity or type.
class WorldError : public planner::InputError {
 public:
  using planner::InputError::InputError;
};

// A plan step resolved in the world's task: schema and object indices.
struct WorldStep {
  int action = -1;
  std::vector<int> args;
  std::string text;  // "(pick arm_1 tray pharmacy)"
};

struct WorldState {
  planner::AtomSet shared;
  // Per task (index): its placeholder facts, once changed. A plan made again after a failure
  // goes on with them: its placeholders are the roles the first plan's robots play.
  std::map<int, planner::AtomSet> own;
};

// What a step may read and write, as atoms with -1 for "any object" (a quantified variable),
// shared facts only (a task's own placeholder facts never meet another task's).
struct AtomPattern {
  int predicate = 0;
  std::vector<int> args;
  bool add = true;  // for a write: add (true) or delete
};
struct StepAccess {
  std::vector<AtomPattern> reads;
  std::vector<AtomPattern> writes;
};
// Whether `later` must stay after `earlier` when `earlier` comes first: `later` reads what
// `earlier` writes, writes what it reads, or writes the opposite of what it writes.
bool must_follow(const StepAccess& earlier, const StepAccess& later);

// What a world is made of: the domain and the scenario's objects and init, placeholders and
// their facts included (PlanningScenario::world_objects, world_init).
struct WorldDescription {
  std::string domain_file;  // empty: no world
  std::shared_ptr<const planner::pddl::ast::Domain> domain;  // parsed once; null: read the file
  std::string objects;
  std::string init;
  std::vector<std::string> placeholders;  // their names
};

class World {
 public:
  // The world of goal tasks: the domain with the scenario's objects and init (placeholders and
  // their facts included); `placeholders` names the placeholder objects. Throws
  // planner::InputError when the domain or the world does not parse or check.
  World(std::shared_ptr<const planner::pddl::ast::Domain> domain, const std::string& objects,
        const std::string& init, const std::vector<std::string>& placeholders);
  // The world of one task given as a problem file: its own objects and :init.
  World(std::shared_ptr<const planner::pddl::ast::Domain> domain,
        const std::string& problem_text, const std::string& problem_name);
  // The same from the domain's text (parsed here).
  World(const std::string& domain_text, const std::string& domain_file, const std::string& objects,
        const std::string& init, const std::vector<std::string>& placeholders);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const planner::LiftedTask& task() const { return task_; }
  WorldState initial_state() const;

  // "(pick arm_1 tray pharmacy)" in this world; throws WorldError.
  WorldStep resolve(const std::string& step) const;
  // "(at tray ward-a)": a fact the world keeps (a basic predicate over objects of its types,
  // no placeholder robot). Throws WorldError.
  planner::GroundAtom parse_fact(const std::string& fact) const;
  // The goal (a PDDL goal over the world's objects) as a formula of task(). Throws
  // planner::InputError.
  planner::Formula parse_goal(const std::string& goal) const;
  // The world's own goal: the problem's, for a problem-file world; (and) otherwise.
  const planner::Formula& own_goal() const { return task_.goal; }

  // Empty when `step` may start in `state` as a step of task `task`; otherwise what is false
  // (each unsatisfied literal, as PDDL).
  std::vector<std::string> unmet_precondition(const WorldState& state, int task,
                                              const WorldStep& step);
  std::vector<std::string> unmet_goal(const WorldState& state, int task,
                                      const planner::Formula& goal);
  // The effects of `step` evaluated in `state` (conditions, quantifiers), to apply later.
  struct Effects {
    std::vector<planner::GroundAtom> adds, deletes;
  };
  Effects effects(const WorldState& state, int task, const WorldStep& step);
  void apply(WorldState& state, int task, const Effects& effects) const;
  void apply(WorldState& state, int task, const WorldStep& step);  // effects(), then apply()

  // `own`: with the task's own placeholder facts too (two steps of one task's plans).
  StepAccess access(const WorldStep& step, bool own = false) const;
  // What a goal reads (no writes): the completion of a task whose goal counts on a step in
  // flight waits for that step.
  StepAccess access(const planner::Formula& goal) const;
  bool is_own(const planner::GroundAtom& atom) const;  // names a placeholder

  // The shared facts as PDDL, sorted: "(at tray ward-a)".
  std::vector<std::string> facts(const WorldState& state) const;
  // The :objects and :init texts of a new task's problem in `state`: the world's objects; the
  // shared facts, the placeholders' initial facts and the function values.
  const std::string& objects_text() const { return objects_; }
  std::string init_text(const WorldState& state) const;
  // The same for planning task `task` again: its own placeholder facts as they are now.
  std::string init_text(const WorldState& state, int task) const;
  std::string atom_text(const planner::GroundAtom& atom) const;

 private:
  void index_placeholders(const std::vector<std::string>& placeholders);
  // shared + the task's own facts, as formulas see them (derived atoms included)
  const planner::AtomSet& view(const WorldState& state, int task);
  void bind(const WorldStep& step);
  // Reads of `f` under `bound` (slot -> object, -1 unbound) into `out`.
  void collect_reads(const planner::Formula& f, const std::vector<int>& bound,
                     std::vector<AtomPattern>& out, bool own = false) const;
  std::optional<AtomPattern> pattern(const planner::Atom& atom, const std::vector<int>& bound,
                                     bool own = false) const;

  std::shared_ptr<const planner::pddl::ast::Domain> domain_;
  std::string objects_;
  planner::LiftedTask task_;
  std::vector<char> placeholder_;  // per object
  planner::AtomSet initial_own_;   // the placeholders' initial facts
  std::vector<std::vector<int>> basic_of_derived_;  // per predicate: basic predicates it reads
  std::unique_ptr<planner::FormulaEvaluator> eval_;
  std::unique_ptr<planner::AxiomStateView> axioms_;
  std::vector<int> binding_;
  planner::AtomSet scratch_;
};

}  // namespace fleetplan::dispatcher
