// Replays a plan (operator names, IPC format) on a GroundTask, evaluating axioms layer by
// layer: an independent check that grounding kept what plans need, with the right effects.
#pragma once

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "planner/ground_task.h"
#include "planner/lifted_task.h"

namespace fleetplan::planner::testing {

inline std::vector<std::string> read_plan(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> steps;
  std::string line;
  while (std::getline(in, line)) {
    const auto open = line.find('(');
    if (open == std::string::npos || line.find(';') < open) continue;
    const std::string step = planner::lower(line.substr(open, line.rfind(')') - open + 1));
    // Normalise white space to single blanks.
    std::istringstream words(step);
    std::string w, out;
    while (words >> w) out += (out.empty() || w == ")" ? "" : " ") + w;
    steps.push_back(out);
  }
  return steps;
}

struct ReplayResult {
  bool ok = false;
  std::string error;
  long cost = 0;
  int skipped = 0;
};

class PlanReplayer {
 public:
  explicit PlanReplayer(const GroundTask& task) : task_(task) {
    for (OperatorId o = 0; o < task.num_operators(); ++o) {
      by_name_.emplace(task.operators[o].name, o);
    }
  }

  // Also check, in every state visited, that at most one fact of each group holds (the mutex
  // groups of GroundStatistics, on this task's facts).
  void check_mutex_groups(const std::vector<std::vector<FactId>>* groups) { groups_ = groups; }

  // A random walk of up to `steps` applicable operators from the initial state, checking the
  // mutex groups on the way; ok unless a group is violated.
  ReplayResult walk(int steps, unsigned seed) {
    ReplayResult r;
    state_.assign(task_.num_facts(), false);
    for (FactId f : task_.initial_state) state_[f] = true;
    evaluate_axioms();
    std::mt19937 random(seed);
    std::vector<const GroundOperator*> applicable;
    for (int i = 0; i < steps; ++i) {
      if (!mutexes_hold(r, "after " + std::to_string(i) + " random steps")) return r;
      applicable.clear();
      for (const auto& op : task_.operators) {
        if (holds(op.precondition)) applicable.push_back(&op);
      }
      if (applicable.empty()) break;
      const GroundOperator& op = *applicable[random() % applicable.size()];
      apply(op);
      r.cost += op.cost;
    }
    r.ok = mutexes_hold(r, "at the end of the walk");
    return r;
  }

  // skip_missing: steps naming no operator of the task are skipped (the task was pruned).
  ReplayResult run(const std::vector<std::string>& plan, bool skip_missing) {
    ReplayResult r;
    state_.assign(task_.num_facts(), false);
    for (FactId f : task_.initial_state) state_[f] = true;
    evaluate_axioms();
    for (std::size_t i = 0; i < plan.size(); ++i) {
      auto [first, last] = by_name_.equal_range(plan[i]);
      if (first == last) {
        if (skip_missing) {
          ++r.skipped;
          continue;
        }
        r.error = "step " + std::to_string(i + 1) + " " + plan[i] + ": no such operator";
        return r;
      }
      if (!mutexes_hold(r, "before step " + std::to_string(i + 1))) return r;
      const GroundOperator* applicable = nullptr;
      for (auto it = first; it != last && !applicable; ++it) {
        if (holds(task_.operators[it->second].precondition)) {
          applicable = &task_.operators[it->second];
        }
      }
      if (!applicable) {
        r.error = "step " + std::to_string(i + 1) + " " + plan[i] + ": not applicable";
        return r;
      }
      apply(*applicable);
      r.cost += applicable->cost;
    }
    if (!mutexes_hold(r, "at the end")) return r;
    if (!holds(task_.goal)) {
      r.error = "the goal does not hold at the end";
      return r;
    }
    r.ok = true;
    return r;
  }

 private:
  bool mutexes_hold(ReplayResult& r, const std::string& where) const {
    if (!groups_) return true;
    for (const auto& group : *groups_) {
      std::string names;
      int count = 0;
      for (FactId f : group) {
        if (!state_[f]) continue;
        ++count;
        names += " " + task_.facts[f].name;
      }
      if (count > 1) {
        r.error = "mutex group violated " + where + ":" + names;
        return false;
      }
    }
    return true;
  }

  bool holds(const Condition& c) const {
    for (FactId f : c.pos) {
      if (!state_[f]) return false;
    }
    for (FactId f : c.neg) {
      if (state_[f]) return false;
    }
    return true;
  }

  void apply(const GroundOperator& op) {
    std::vector<FactId> adds, dels;
    for (const auto& e : op.effects) {
      if (holds(e.condition)) (e.is_add ? adds : dels).push_back(e.fact);
    }
    for (FactId f : dels) state_[f] = false;
    for (FactId f : adds) state_[f] = true;  // add wins
    evaluate_axioms();
  }

  void evaluate_axioms() {
    for (FactId f = 0; f < task_.num_facts(); ++f) {
      if (task_.facts[f].is_derived) state_[f] = false;
    }
    std::size_t begin = 0;
    while (begin < task_.axioms.size()) {
      std::size_t end = begin;
      while (end < task_.axioms.size() && task_.axioms[end].layer == task_.axioms[begin].layer) {
        ++end;
      }
      for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t a = begin; a < end; ++a) {
          const GroundAxiom& ax = task_.axioms[a];
          if (!state_[ax.head] && holds(ax.body)) {
            state_[ax.head] = true;
            changed = true;
          }
        }
      }
      begin = end;
    }
  }

  const GroundTask& task_;
  std::unordered_multimap<std::string, OperatorId> by_name_;
  std::vector<bool> state_;
  const std::vector<std::vector<FactId>>* groups_ = nullptr;
};

}  // namespace fleetplan::planner::testing
