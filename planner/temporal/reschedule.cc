#include "planner/temporal/reschedule.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace fleetplan::planner::temporal {

namespace {

// The facts a step reads and those it may change (conditional effects count, whether or not
// they fire: the order must hold in every state the plan can pass through).
void reads_and_writes(const GroundOperator& op, std::vector<FactId>& reads,
                      std::vector<FactId>& writes) {
  const auto read = [&](const Condition& c) {
    reads.insert(reads.end(), c.pos.begin(), c.pos.end());
    reads.insert(reads.end(), c.neg.begin(), c.neg.end());
  };
  read(op.precondition);
  for (const GroundEffect& e : op.effects) {
    read(e.condition);
    writes.push_back(e.fact);
  }
  for (auto* v : {&reads, &writes}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
}

// The predecessors of each step, ascending.
std::vector<std::vector<int>> deorder(const GroundTask& task, const std::vector<OperatorId>& plan) {
  const int n = static_cast<int>(plan.size());
  std::vector<std::vector<int>> after(n);
  if (!task.axioms.empty()) {
    for (int i = 1; i < n; ++i) after[i] = {i - 1};
    return after;
  }
  std::vector<int> last_writer(task.num_facts(), -1);
  std::vector<std::vector<int>> readers(task.num_facts());
  for (int i = 0; i < n; ++i) {
    std::vector<FactId> reads, writes;
    reads_and_writes(task.operators[plan[i]], reads, writes);
    std::vector<int>& pred = after[i];
    for (FactId f : reads) {
      if (last_writer[f] >= 0) pred.push_back(last_writer[f]);
    }
    for (FactId f : writes) {
      if (last_writer[f] >= 0) pred.push_back(last_writer[f]);
      for (int r : readers[f]) pred.push_back(r);
    }
    std::sort(pred.begin(), pred.end());
    pred.erase(std::unique(pred.begin(), pred.end()), pred.end());
    pred.erase(std::remove(pred.begin(), pred.end(), i), pred.end());
    for (FactId f : reads) readers[f].push_back(i);
    for (FactId f : writes) {
      last_writer[f] = i;
      readers[f].clear();
    }
  }
  return after;
}

// Drops k from after[i] when another predecessor of i already follows k. Plans are short
// (hundreds of steps), so reachability by sorted-set merging is cheap enough.
void reduce(std::vector<std::vector<int>>& after) {
  const int n = static_cast<int>(after.size());
  std::vector<std::vector<int>> ancestors(n);  // strict, ascending
  for (int i = 0; i < n; ++i) {
    std::vector<int> all;
    for (int k : after[i]) {
      std::vector<int> merged;
      std::set_union(all.begin(), all.end(), ancestors[k].begin(), ancestors[k].end(),
                     std::back_inserter(merged));
      all = std::move(merged);
    }
    std::vector<int> direct;
    for (int k : after[i]) {
      if (!std::binary_search(all.begin(), all.end(), k)) direct.push_back(k);
    }
    std::vector<int> with_direct;
    std::set_union(all.begin(), all.end(), after[i].begin(), after[i].end(),
                   std::back_inserter(with_direct));
    ancestors[i] = std::move(with_direct);
    after[i] = std::move(direct);
  }
}

}  // namespace

Schedule reschedule(const GroundTask& task, const std::vector<OperatorId>& plan,
                    const std::vector<double>& durations, const RescheduleOptions& options) {
  if (durations.size() != plan.size()) {
    throw std::invalid_argument("reschedule: one duration per plan step expected");
  }
  std::vector<std::vector<int>> after = deorder(task, plan);
  if (options.transitive_reduction) reduce(after);
  Schedule schedule;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (durations[i] < 0) throw std::invalid_argument("reschedule: negative duration");
    ScheduledStep step;
    step.op = plan[i];
    step.duration = durations[i];
    step.after = std::move(after[i]);
    // Predecessors come earlier in the plan, so plan order is a topological order.
    for (int k : step.after) {
      const ScheduledStep& p = schedule.steps[k];
      step.start = std::max(step.start, p.start + p.duration + options.separation);
    }
    schedule.makespan = std::max(schedule.makespan, step.start + step.duration);
    schedule.sequential_makespan +=
        step.duration + (i + 1 < plan.size() ? options.separation : 0.0);
    schedule.steps.push_back(std::move(step));
  }
  return schedule;
}

TemporalPlan to_temporal_plan(const GroundTask& task, const Schedule& schedule) {
  TemporalPlan plan;
  for (const ScheduledStep& s : schedule.steps) {
    const std::string& name = task.operators[s.op].name;
    TemporalStep step;
    step.time = s.start;
    step.duration = s.duration;
    std::istringstream words(name.substr(1, name.size() - 2));
    words >> step.action;
    for (std::string arg; words >> arg;) step.args.push_back(arg);
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

}  // namespace fleetplan::planner::temporal
