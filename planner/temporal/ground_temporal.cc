// ground_temporal: the classical grounder on the snap-compiled task, then the temporal
// annotations (pairs of snaps, durations, invariants, timed literals) laid over its operators.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include "planner/ground/grounder.h"
#include "planner/temporal/temporal_task.h"

namespace fleetplan::planner::temporal {

namespace {

using AtomKey = std::pair<int, std::vector<int>>;

std::optional<double> evaluate(const NumericExpression& e, const std::vector<int>& args,
                               const std::map<AtomKey, double>& values) {
  using Kind = NumericExpression::Kind;
  switch (e.kind) {
    case Kind::kConstant:
      return e.value;
    case Kind::kFunction: {
      AtomKey key{e.function, {}};
      for (const Term& t : e.args) key.second.push_back(t.is_variable() ? args[t.index] : t.index);
      const auto it = values.find(key);
      if (it == values.end()) return std::nullopt;
      return it->second;
    }
    case Kind::kNegate: {
      const auto v = evaluate(e.children.front(), args, values);
      if (!v) return std::nullopt;
      return -*v;
    }
    default:
      break;
  }
  std::optional<double> result;
  for (const NumericExpression& child : e.children) {
    const auto v = evaluate(child, args, values);
    if (!v) return std::nullopt;
    if (!result) {
      result = v;
    } else if (e.kind == Kind::kAdd) {
      *result += *v;
    } else if (e.kind == Kind::kSubtract) {
      *result -= *v;
    } else if (e.kind == Kind::kMultiply) {
      *result *= *v;
    } else {
      if (*v == 0) return std::nullopt;
      *result /= *v;
    }
  }
  return result;
}

void flatten(const Formula& f, std::vector<const Formula*>& out) {
  if (f.kind == Formula::Kind::kAnd) {
    for (const Formula& child : f.children) flatten(child, out);
  } else if (f.kind != Formula::Kind::kTrue) {
    out.push_back(&f);
  }
}

AtomKey key_of(const Atom& atom, const std::vector<int>& args) {
  AtomKey key{atom.predicate, {}};
  for (const Term& t : atom.args) key.second.push_back(t.is_variable() ? args[t.index] : t.index);
  return key;
}

void sort_unique(std::vector<FactId>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// True when the start's unconditional effects falsify the action's own over-all condition:
// the invariant must hold right after the start, so the instance can never run. (In the IROS
// domain, wait_load_at_machine with ?r = ?h: the relaxation would otherwise let one robot do
// the work of two.)
bool start_breaks_invariant(const GroundOperator& start, const Condition& invariant) {
  const auto net = [&](FactId f, bool add) {
    bool adds = false, deletes = false;
    for (const GroundEffect& e : start.effects) {
      if (e.fact != f || !e.condition.empty()) continue;
      (e.is_add ? adds : deletes) = true;
    }
    return add ? adds : deletes && !adds;  // an add wins over a delete
  };
  for (FactId f : invariant.pos) {
    if (net(f, false)) return true;
  }
  for (FactId f : invariant.neg) {
    if (net(f, true)) return true;
  }
  return false;
}

}  // namespace

int GroundTemporalTask::find_durative(const std::string& name) const {
  for (std::size_t i = 0; i < actions.size(); ++i) {
    if (actions[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

OperatorId GroundTemporalTask::find_instant(const std::string& name) const {
  for (OperatorId op : instant) {
    if (task.operators[op].name == name) return op;
  }
  return -1;
}

GroundTemporalTask ground_temporal(const LiftedTemporalTask& lifted,
                                   const TemporalGroundOptions& options) {
  using Role = LiftedTemporalTask::Role;
  using Kind = GroundTemporalTask::Kind;
  GroundOptions ground_options;
  ground_options.remove_irrelevant = options.remove_irrelevant;
  // The snap actions' invariants look facts up by atom: keep every fact that can change.
  ground_options.remove_constant_facts = false;
  GroundTemporalTask out;
  out.task = ground(lifted.task, nullptr, ground_options);
  out.minimize_total_time = lifted.task.metric == Metric::kMinimizeTotalTime;
  const GroundTask& task = out.task;

  std::map<AtomKey, FactId> fact_of;
  for (FactId f = 0; f < task.num_facts(); ++f) {
    fact_of.emplace(AtomKey{task.facts[f].predicate, task.facts[f].args}, f);
  }
  std::map<AtomKey, double> values;
  for (const FunctionValue& v : lifted.task.init_values) values[{v.function, v.args}] = v.value;

  out.kind.assign(task.operators.size(), Kind::kUnusable);
  out.durative_of.assign(task.operators.size(), -1);
  // (schema, args) -> index into out.actions
  std::map<AtomKey, int> pair_of;
  for (OperatorId op = 0; op < task.num_operators(); ++op) {
    const GroundOperator& o = task.operators[op];
    const Role role = lifted.role[o.action];
    if (role == Role::kInstant) {
      out.kind[op] = Kind::kInstant;
      out.instant.push_back(op);
      continue;
    }
    if (role == Role::kTimedLiteral) {
      out.kind[op] = Kind::kTimedLiteral;
      continue;
    }
    const int schema = lifted.schema_of_action[o.action];
    const auto [it, inserted] =
        pair_of.try_emplace(AtomKey{schema, o.args}, static_cast<int>(out.actions.size()));
    if (inserted) out.actions.emplace_back();
    GroundDurativeAction& a = out.actions[it->second];
    (role == Role::kStart ? a.start : a.end) = op;
  }

  // Annotate the pairs; instances lacking a snap or a defined duration become unusable.
  std::size_t dropped = 0;
  std::vector<GroundDurativeAction> kept;
  for (const auto& [key, index] : pair_of) {
    GroundDurativeAction a = out.actions[index];
    const DurativeSchema& schema = lifted.durative[key.first];
    const std::vector<int>& args = key.second;
    if (a.start < 0 || a.end < 0) {
      ++dropped;
      continue;
    }
    std::optional<double> lo = 0.0, hi = kUnbounded;
    if (schema.min_duration) lo = evaluate(*schema.min_duration, args, values);
    if (schema.max_duration) hi = evaluate(*schema.max_duration, args, values);
    if (!lo || !hi || *hi < *lo || *hi < 0) {
      ++dropped;
      continue;
    }
    a.min_duration = std::max(0.0, *lo);
    a.max_duration = *hi;
    a.name = "(" + schema.name;
    for (int object : args) a.name += " " + task.object_names[object];
    a.name += ")";
    std::vector<const Formula*> conjuncts;
    flatten(schema.over_all, conjuncts);
    for (const Formula* c : conjuncts) {
      const bool negated = c->kind == Formula::Kind::kNot;
      const Formula& body = negated ? c->children.front() : *c;
      if (body.kind == Formula::Kind::kEquals) continue;  // the grounder checked it
      if (body.kind != Formula::Kind::kAtom) {
        throw UnsupportedFeature(c->where, "over-all conditions must be conjunctions of literals");
      }
      const auto fact = fact_of.find(key_of(body.atom, args));
      if (fact == fact_of.end()) continue;  // static, checked by the grounder
      (negated ? a.invariant.neg : a.invariant.pos).push_back(fact->second);
    }
    sort_unique(a.invariant.pos);
    sort_unique(a.invariant.neg);
    if (start_breaks_invariant(task.operators[a.start], a.invariant)) {
      ++dropped;
      continue;
    }
    Atom running;
    running.predicate = lifted.task.find_predicate("running-" + schema.name);
    for (std::size_t i = 0; i < args.size(); ++i) running.args.push_back(Term::variable(int(i)));
    a.running = fact_of.at(key_of(running, args));
    const GroundOperator& end = task.operators[a.end];
    a.end_reads = end.precondition.pos;
    a.end_reads.insert(a.end_reads.end(), end.precondition.neg.begin(), end.precondition.neg.end());
    for (const GroundEffect& e : end.effects) {
      a.end_reads.insert(a.end_reads.end(), e.condition.pos.begin(), e.condition.pos.end());
      a.end_reads.insert(a.end_reads.end(), e.condition.neg.begin(), e.condition.neg.end());
      a.end_writes.push_back(e.fact);
    }
    sort_unique(a.end_reads);
    sort_unique(a.end_writes);
    kept.push_back(std::move(a));
  }
  out.actions = std::move(kept);
  for (std::size_t i = 0; i < out.actions.size(); ++i) {
    const GroundDurativeAction& a = out.actions[i];
    out.kind[a.start] = Kind::kStart;
    out.kind[a.end] = Kind::kEnd;
    out.durative_of[a.start] = out.durative_of[a.end] = static_cast<int>(i);
  }

  for (const LiftedTimedLiteral& l : lifted.timed_literals) {
    const auto fact = fact_of.find(AtomKey{l.atom.predicate, l.atom.args});
    if (fact == fact_of.end()) continue;  // irrelevant to the goal
    out.timed_literals.push_back({l.time, fact->second, !l.negated});
  }
  std::stable_sort(out.timed_literals.begin(), out.timed_literals.end(),
                   [](const auto& a, const auto& b) { return a.time < b.time; });
  spdlog::debug("temporal: {} durative instances ({} dropped), {} instantaneous, {} timed literals",
                out.actions.size(), dropped, out.instant.size(), out.timed_literals.size());
  return out;
}

}  // namespace fleetplan::planner::temporal
