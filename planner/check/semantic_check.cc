#include "planner/check/semantic_check.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <boost/container_hash/hash.hpp>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <random>
#include <unordered_map>
#include <unordered_set>

#include "planner/pddl/front_end.h"
#include "planner/search/state_model.h"
#include "planner/temporal/temporal_files.h"
#include "planner/temporal/temporal_task.h"
#include "planner/validate/axiom_evaluator.h"
#include "planner/validate/formula_evaluator.h"
#include "planner/validate/validator.h"
#include "planner/validate/world_state.h"

namespace fleetplan::planner::check {

using Kind = SemanticDifference::Kind;

const char* to_string(Kind kind) {
  switch (kind) {
    case Kind::kFact:
      return "basic fact";
    case Kind::kDerivedFact:
      return "derived fact";
    case Kind::kGoal:
      return "goal verdict";
    case Kind::kOnlyGroundApplicable:
      return "applicable only in the ground task";
    case Kind::kOnlyLiftedApplicable:
      return "applicable only in the lifted task";
    case Kind::kSuccessor:
      return "successor state";
    case Kind::kCost:
      return "action cost";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
using Bits = std::vector<StateWord>;

struct BitsHash {
  std::size_t operator()(const Bits& b) const { return boost::hash_range(b.begin(), b.end()); }
};

// A lifted action instance: the schema and the objects of its parameters.
struct LiftedInstance {
  int action = -1;
  std::vector<int> binding;  // slot -> object, as the evaluator filled it
};

// A state of the walk: the ground state and the lifted state (basic atoms) side by side.
struct Node {
  Bits ground;
  AtomSet lifted;
  int parent = -1;     // index into Checker::trail_, -1 for the initial state
  std::string action;  // the action that led here
};

class Checker {
 public:
  Checker(const LiftedTask& lifted, const GroundTask& ground, const SemanticCheckOptions& options)
      : lifted_(lifted),
        ground_(ground),
        options_(options),
        model_(ground),
        eval_(lifted),
        view_(lifted, eval_),
        binding_(std::max(eval_.max_slots(), 1), -1),
        start_(Clock::now()),
        last_progress_(start_) {
    for (FactId f = 0; f < ground.num_facts(); ++f) {
      const Fact& fact = ground.facts[f];
      if (fact.predicate < 0) continue;  // made up by normalisation: no lifted atom
      atom_of_fact_.emplace_back(f, GroundAtom{fact.predicate, fact.args});
      fact_of_atom_.emplace(atom_of_fact_.back().second, f);
    }
    for (const GroundAtom& a : lifted.init) {
      if (!fact_of_atom_.count(a)) constant_atoms_.insert(a);
    }
    preconditions_.resize(lifted.actions.size());
    for (std::size_t a = 0; a < lifted.actions.size(); ++a) {
      flatten_conjunction(lifted.actions[a].precondition, preconditions_[a]);
    }
  }

  SemanticCheckReport run() {
    Node init{model_.initial_state(), initial_state(lifted_), -1, ""};
    breadth_first(init);
    std::mt19937 random(options_.seed);
    for (int w = 0; w < options_.random_walks && !out_of_time(); ++w) walk(init, random);
    report_.seconds = seconds();
    return std::move(report_);
  }

 private:
  // --- exploration -------------------------------------------------------------------------

  void breadth_first(const Node& init) {
    if (options_.bfs_states <= 0) return;
    std::deque<Node> queue;
    std::unordered_set<Bits, BitsHash> queued;
    queue.push_back(init);
    queued.insert(init.ground);
    int expanded = 0;
    while (!queue.empty() && expanded < options_.bfs_states && !out_of_time()) {
      Node node = std::move(queue.front());
      queue.pop_front();
      ++expanded;
      const int self = remember(node);
      std::vector<Node> next = visit(node, self);
      for (Node& n : next) {
        if (static_cast<int>(queued.size()) >= options_.bfs_states) break;
        if (queued.insert(n.ground).second) queue.push_back(std::move(n));
      }
    }
  }

  void walk(const Node& init, std::mt19937& random) {
    Node node = init;
    for (int step = 0; step <= options_.walk_length && !out_of_time(); ++step) {
      const int self = remember(node);
      std::vector<Node> next = visit(node, self);
      if (next.empty() || step == options_.walk_length) return;
      node =
          std::move(next[std::uniform_int_distribution<std::size_t>(0, next.size() - 1)(random)]);
    }
  }

  // Compares the state and its transitions (once per distinct ground state); returns the
  // successors both sides agree exist, for the exploration to go on from.
  std::vector<Node> visit(const Node& node, int self) {
    std::vector<Node> next;
    const bool first_visit = checked_.insert(node.ground).second;
    if (first_visit) ++report_.states;
    const StateView view(node.ground);
    const AtomSet& full = view_.of(node.lifted);
    if (first_visit) compare_state(view, node.lifted, full, self);

    std::map<std::string, std::vector<OperatorId>> ground_by_name;
    applicable_.clear();
    model_.applicable_operators(view, applicable_);
    for (OperatorId o : applicable_) ground_by_name[ground_.operators[o].name].push_back(o);
    std::map<std::string, LiftedInstance> lifted_by_name = lifted_applicable(full);

    for (const auto& [name, ops] : ground_by_name) {
      auto it = lifted_by_name.find(name);
      if (it == lifted_by_name.end()) {
        if (first_visit) {
          difference(Kind::kOnlyGroundApplicable, name, {explain_precondition(ops[0], view)}, view,
                     self);
        }
        continue;
      }
      AtomSet lifted_next = node.lifted;
      LiftedInstance& instance = it->second;
      apply_action(lifted_.actions[instance.action], instance.binding, full, eval_, lifted_next);
      for (OperatorId o : ops) {
        Node n{Bits(model_.words_per_state()), lifted_next, self, name};
        model_.apply(view, o, n.ground);
        if (first_visit) {
          ++report_.transitions;
          compare_successor(o, instance, n, view, self);
        }
        next.push_back(std::move(n));
      }
    }
    if (first_visit) {
      for (auto& [name, instance] : lifted_by_name) {
        if (ground_by_name.count(name)) continue;
        AtomSet lifted_next = node.lifted;
        apply_action(lifted_.actions[instance.action], instance.binding, full, eval_, lifted_next);
        if (lifted_next == node.lifted) {
          ++report_.lifted_noops;  // no effect: the grounder drops such operators
        } else if (options_.complete) {
          difference(Kind::kOnlyLiftedApplicable, name, changes(node.lifted, lifted_next), view,
                     self);
        } else {
          ++report_.lifted_unmatched;
        }
      }
    }
    progress();
    return next;
  }

  // Every lifted action instance whose precondition holds in `full`, by its printed name.
  std::map<std::string, LiftedInstance> lifted_applicable(const AtomSet& full) {
    std::map<std::string, LiftedInstance> out;
    for (std::size_t a = 0; a < lifted_.actions.size(); ++a) {
      const Action& action = lifted_.actions[a];
      std::fill(binding_.begin(), binding_.end(), -1);
      eval_.search(action.parameters, preconditions_[a], binding_, full, [&] {
        std::string name = "(" + action.name;
        for (const Variable& v : action.parameters)
          name += " " + lifted_.objects[binding_[v.slot]].name;
        name += ")";
        out.emplace(std::move(name), LiftedInstance{static_cast<int>(a), binding_});
        return false;  // every binding
      });
    }
    return out;
  }

  // --- comparisons -------------------------------------------------------------------------

  void compare_state(const StateView& view, const AtomSet& basic, const AtomSet& full, int self) {
    std::vector<std::string> basic_diff, derived_diff;
    compare_facts(view, full, basic, true, basic_diff, derived_diff);
    if (!basic_diff.empty()) difference(Kind::kFact, "", basic_diff, view, self);
    if (!derived_diff.empty()) difference(Kind::kDerivedFact, "", derived_diff, view, self);
    std::fill(binding_.begin(), binding_.end(), -1);
    const bool g = model_.is_goal(view), l = eval_.holds(lifted_.goal, binding_, full);
    if (g != l) {
      difference(Kind::kGoal, "", {fmt::format("goal: ground {}, lifted {}", g, l)}, view, self);
    }
  }

  // The facts of `view` against the lifted atoms `lifted` (`basic`: its basic ones), derived
  // facts too when `with_derived`: a line per difference into `basic_diff` or `derived_diff`.
  // With a complete grounding also every lifted atom that is neither a fact nor constant, and
  // every atom the grounder evaluated away as constant that no longer holds.
  void compare_facts(const StateView& view, const AtomSet& lifted, const AtomSet& basic,
                     bool with_derived, std::vector<std::string>& basic_diff,
                     std::vector<std::string>& derived_diff) const {
    for (const auto& [f, atom] : atom_of_fact_) {
      const bool derived = ground_.facts[f].is_derived;
      if (derived && !with_derived) continue;
      const bool g = view.test(f), l = lifted.count(atom) > 0;
      if (g == l) continue;
      (derived ? derived_diff : basic_diff)
          .push_back(fmt::format("{}: ground {}, lifted {}", ground_.facts[f].name, g, l));
    }
    if (!options_.complete) return;
    for (const GroundAtom& a : lifted) {
      if (fact_of_atom_.count(a) || constant_atoms_.count(a)) continue;
      (lifted_.predicates[a.predicate].is_derived ? derived_diff : basic_diff)
          .push_back(atom_name(a) + ": true in the lifted state, not a fact of the ground task");
    }
    for (const GroundAtom& a : constant_atoms_) {
      if (!basic.count(a)) {
        basic_diff.push_back(atom_name(a) + ": constant for the grounder, false now");
      }
    }
  }

  void compare_successor(OperatorId o, const LiftedInstance& instance, const Node& n,
                         const StateView& before, int self) {
    // Basic facts only: the derived ones are compared when the state is visited.
    std::vector<std::string> diff;
    compare_facts(StateView(n.ground), n.lifted, n.lifted, false, diff, diff);
    if (!diff.empty()) difference(Kind::kSuccessor, n.action, diff, before, self);
    if (!lifted_.has_action_costs) return;
    double cost = 0;
    const Action& action = lifted_.actions[instance.action];
    if (action.cost) {
      const auto value = eval_.evaluate(*action.cost, instance.binding, nullptr);
      cost = value ? *value : -1;
    }
    if (std::llround(cost) != ground_.operators[o].cost) {
      difference(Kind::kCost, n.action,
                 {fmt::format("cost: ground {}, lifted {}", ground_.operators[o].cost, cost)},
                 before, self);
    }
  }

  // --- reporting ---------------------------------------------------------------------------

  void difference(Kind kind, const std::string& action, std::vector<std::string> details,
                  const StateView& view, int self) {
    ++report_.differences;
    if (report_.reported.size() >= options_.max_reported) return;
    SemanticDifference d;
    d.kind = kind;
    d.action = action;
    d.details = std::move(details);
    for (FactId f = 0; f < ground_.num_facts(); ++f) {
      if (!ground_.facts[f].is_derived && view.test(f)) {
        d.state += (d.state.empty() ? "" : " ") + ground_.facts[f].name;
      }
    }
    for (int i = self; i >= 0 && trail_[i].first >= 0; i = trail_[i].first) {
      d.path.push_back(trail_[i].second);
    }
    std::reverse(d.path.begin(), d.path.end());
    report_.reported.push_back(std::move(d));
  }

  // Why the successor generator's operator should not apply: the lifted precondition, as the
  // ground operator's precondition facts that hold.
  std::string explain_precondition(OperatorId o, const StateView& view) const {
    std::string s = "ground precondition holds:";
    const Condition& pre = ground_.operators[o].precondition;
    for (FactId f : pre.pos) s += fmt::format(" {}={}", ground_.facts[f].name, view.test(f));
    for (FactId f : pre.neg) s += fmt::format(" (not {})={}", ground_.facts[f].name, !view.test(f));
    return s + "; the lifted precondition does not";
  }

  std::vector<std::string> changes(const AtomSet& before, const AtomSet& after) const {
    std::vector<std::string> out;
    for (const GroundAtom& a : after) {
      if (!before.count(a)) out.push_back("adds " + atom_name(a));
    }
    for (const GroundAtom& a : before) {
      if (!after.count(a)) out.push_back("deletes " + atom_name(a));
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  std::string atom_name(const GroundAtom& a) const {
    std::string s = "(" + lifted_.predicates[a.predicate].name;
    for (int o : a.args) s += " " + lifted_.objects[o].name;
    return s + ")";
  }

  // The path to a node: its parent's trail index and the action that led to it.
  int remember(const Node& node) {
    trail_.emplace_back(node.parent, node.action);
    return static_cast<int>(trail_.size()) - 1;
  }

  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  bool out_of_time() {
    if (options_.time_limit_s <= 0 || seconds() < options_.time_limit_s) return false;
    report_.timed_out = true;
    return true;
  }

  void progress() {
    if (options_.progress_interval_s <= 0) return;
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_progress_).count() <
        options_.progress_interval_s) {
      return;
    }
    last_progress_ = now;
    const double t = seconds();
    spdlog::info("check: {} states, {} transitions, {} differences, {:.0f} states/s, t={:.1f}s",
                 report_.states, report_.transitions, report_.differences,
                 t > 0 ? static_cast<double>(report_.states) / t : 0.0, t);
  }

  const LiftedTask& lifted_;
  const GroundTask& ground_;
  const SemanticCheckOptions& options_;
  StateModel model_;
  FormulaEvaluator eval_;
  AxiomStateView view_;
  std::vector<int> binding_;
  std::vector<std::pair<FactId, GroundAtom>> atom_of_fact_;
  std::unordered_map<GroundAtom, FactId, GroundAtomHash> fact_of_atom_;
  AtomSet constant_atoms_;  // true initially, not facts of the ground task
  std::vector<std::vector<const Formula*>> preconditions_;
  std::vector<OperatorId> applicable_;
  std::unordered_set<Bits, BitsHash> checked_;
  std::vector<std::pair<int, std::string>> trail_;
  SemanticCheckReport report_;
  Clock::time_point start_, last_progress_;
};

}  // namespace

std::string SemanticCheckReport::format() const {
  std::string s = fmt::format(
      "{} states, {} transitions compared; {} difference{}{} ({:.2f} s; {} lifted no-op "
      "actions{})\n",
      states, transitions, differences, differences == 1 ? "" : "s",
      timed_out ? ", stopped at the time limit" : "", seconds, lifted_noops,
      lifted_unmatched ? fmt::format(", {} lifted actions pruned as irrelevant", lifted_unmatched)
                       : "");
  for (const SemanticDifference& d : reported) {
    s += fmt::format("difference: {}{}\n", to_string(d.kind),
                     d.action.empty() ? "" : " " + d.action);
    for (const std::string& line : d.details) s += "  " + line + "\n";
    std::string path;
    for (const std::string& a : d.path) path += (path.empty() ? "" : " ") + a;
    s += "  path from the initial state: " + (path.empty() ? "(none)" : path) + "\n";
    s += "  state: " + d.state + "\n";
  }
  if (reported.size() < differences) {
    s += fmt::format("({} more differences not shown)\n", differences - reported.size());
  }
  return s;
}

LiftedTask load_checked_task(const std::string& domain_file, const std::string& problem_file,
                             bool strict, std::vector<Diagnostic>* warnings, bool* is_temporal) {
  const bool durative = temporal::is_temporal_domain(domain_file);
  if (is_temporal) *is_temporal = durative;
  if (durative) {
    return temporal::load_temporal_task(domain_file, problem_file, warnings).task;
  }
  pddl::FrontEndOptions options;
  options.strict = strict;
  return pddl::load_task(domain_file, problem_file, options, warnings);
}

SemanticCheckReport check_semantics(const LiftedTask& lifted, const GroundTask& ground,
                                    const SemanticCheckOptions& options) {
  Checker checker(lifted, ground, options);
  return checker.run();
}

}  // namespace fleetplan::planner::check
