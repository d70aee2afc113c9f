#include "planner/temporal/search_node.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fleetplan::planner::temporal {

std::vector<StateWord> key_of(const SearchNode& node) {
  std::vector<StateWord> key = node.state;
  key.push_back(static_cast<StateWord>(node.next_til));
  return key;
}

std::unique_ptr<SearchNode> make_root(const GroundTemporalTask& t) {
  auto root = std::make_unique<SearchNode>();
  root->state.assign(words_for_facts(t.task.num_facts()), 0);
  for (FactId f : t.task.initial_state) set_bit(root->state, f);
  root->last_writer.assign(t.task.num_facts(), 0);
  root->readers.resize(t.task.num_facts());
  return root;
}

std::unique_ptr<SearchNode> apply_happening(const GroundTemporalTask& t, const SearchNode& parent,
                                            Kind kind, int index, double eps, const SeenSet& seen,
                                            SuccessorStatistics& stats) {
  const GroundTask& task = t.task;
  // Effects: conditions on the old state, deletes before adds.
  std::vector<FactId> adds, dels, reads;
  if (kind == Kind::kTimedLiteral) {
    const GroundTimedLiteral& l = t.timed_literals[index];
    (l.is_add ? adds : dels).push_back(l.fact);
  } else {
    const OperatorId op = kind == Kind::kStart ? t.actions[index].start
                          : kind == Kind::kEnd ? t.actions[index].end
                                               : index;
    const auto read = [&](const Condition& c) {
      reads.insert(reads.end(), c.pos.begin(), c.pos.end());
      reads.insert(reads.end(), c.neg.begin(), c.neg.end());
    };
    read(task.operators[op].precondition);
    if (kind == Kind::kStart) read(t.actions[index].invariant);
    for (const GroundEffect& e : task.operators[op].effects) {
      read(e.condition);
      if (!StateView(parent.state).satisfies(e.condition)) continue;
      (e.is_add ? adds : dels).push_back(e.fact);
    }
  }
  // The cheap tests first, on the new facts alone: invariants, then duplicates.
  std::vector<StateWord> state = parent.state;
  for (FactId f : dels) clear_bit(state, f);
  for (FactId f : adds) set_bit(state, f);
  for (const auto& [d, s] : parent.open) {
    if (kind == Kind::kEnd && d == index) continue;
    if (!StateView(state).satisfies(t.actions[d].invariant)) return nullptr;
  }
  if (kind == Kind::kStart && !StateView(state).satisfies(t.actions[index].invariant))
    return nullptr;
  state.push_back(static_cast<StateWord>(parent.next_til + (kind == Kind::kTimedLiteral)));
  if (seen.count(state) != 0) {
    ++stats.duplicates;
    return nullptr;
  }
  state.pop_back();

  auto child = std::make_unique<SearchNode>(parent);
  child->state = std::move(state);
  child->helpful.clear();
  int start_node = -1;
  if (kind == Kind::kEnd) {
    for (auto it = child->open.begin(); it != child->open.end(); ++it) {
      if (it->first == index) {
        start_node = it->second;
        child->open.erase(it);
        break;
      }
    }
  }

  // Time (POPF's partial order): after the last change of every fact the event reads, and for
  // every fact it changes, after its last change and after every event that read it since.
  // Events that do not interact may coincide.
  const int n = child->stn.add_node();
  child->stn.add_min_gap(0, n, 0);
  const auto after = [&](int node) {
    if (node > 0) child->stn.add_min_gap(node, n, eps);
  };
  for (FactId f : reads) {
    after(parent.last_writer[f]);
    child->readers[f].push_back(n);
  }
  for (const auto* written : {&adds, &dels}) {
    for (FactId f : *written) {
      after(parent.last_writer[f]);
      for (int reader : parent.readers[f]) after(reader);
      child->last_writer[f] = n;
      child->readers[f].clear();
    }
  }
  // An open action whose end will have to follow this happening must still be running: the
  // happening lies within its maximum duration. Catches an over-long chain under one action
  // now rather than when its end is finally tried.
  const auto touches = [](const std::vector<FactId>& facts, const std::vector<FactId>& sorted) {
    for (FactId f : facts) {
      if (std::binary_search(sorted.begin(), sorted.end(), f)) return true;
    }
    return false;
  };
  for (const auto& [d, s] : child->open) {
    const GroundDurativeAction& a = t.actions[d];
    if (!std::isfinite(a.max_duration)) continue;
    if (touches(reads, a.end_writes) || touches(adds, a.end_reads) || touches(dels, a.end_reads) ||
        touches(adds, a.end_writes) || touches(dels, a.end_writes)) {
      child->stn.add_min_gap(n, s, -(a.max_duration - eps));
    }
  }
  if (kind == Kind::kEnd) {
    const GroundDurativeAction& a = t.actions[index];
    child->stn.add_bounds(start_node, n, a.min_duration, a.max_duration);
  }
  if (kind == Kind::kTimedLiteral) {
    const double at = t.timed_literals[index].time;
    child->stn.add_bounds(0, n, at, at);
    ++child->next_til;
  }
  if (!child->stn.propagate()) {
    ++stats.inconsistent;
    return nullptr;
  }
  if (kind == Kind::kStart) child->open.emplace_back(index, n);
  child->happenings.push_back({kind, index, n, start_node});
  return child;
}

double makespan_bound(const GroundTemporalTask& t, const SearchNode& node) {
  double bound = 0;
  for (const Happening& h : node.happenings) bound = std::max(bound, node.stn.earliest(h.node));
  for (const auto& [d, s] : node.open) {
    bound = std::max(bound, node.stn.earliest(s) + t.actions[d].min_duration);
  }
  return bound;
}

TemporalPlan extract_plan(const GroundTemporalTask& t, const SearchNode& node) {
  TemporalPlan plan;
  std::vector<int> step_of_node(node.stn.num_nodes(), -1);
  for (const Happening& h : node.happenings) {
    if (h.kind == Kind::kTimedLiteral) continue;
    if (h.kind == Kind::kEnd) {
      TemporalStep& step = plan.steps[step_of_node[h.start_node]];
      step.duration = node.stn.earliest(h.node) - node.stn.earliest(h.start_node);
      continue;
    }
    const std::string& name =
        h.kind == Kind::kStart ? t.actions[h.index].name : t.task.operators[h.index].name;
    TemporalStep step;
    step.time = node.stn.earliest(h.node);
    std::istringstream words(name.substr(1, name.size() - 2));
    words >> step.action;
    for (std::string arg; words >> arg;) step.args.push_back(arg);
    step_of_node[h.node] = static_cast<int>(plan.steps.size());
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

}  // namespace fleetplan::planner::temporal
