#include "planner/temporal/temporal_validator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "planner/validate/axiom_evaluator.h"
#include "planner/validate/formula_evaluator.h"
#include "planner/validate/formula_printer.h"
#include "planner/validate/world_state.h"

namespace fleetplan::planner::temporal {

namespace {

// Plans print durations with three decimals: accept half a millisecond of rounding.
constexpr double kDurationSlack = 0.0005;

using Violation = TemporalViolation;
using Kind = TemporalViolation::Kind;

struct Event {
  enum class Type { kStart, kEnd, kInstant, kTimedLiteral };
  Type type = Type::kInstant;
  double time = 0;
  int step = -1;     // plan step, -1 for a timed literal
  int action = -1;   // snap or instantaneous schema of the LiftedTask
  int literal = -1;  // index into timed_literals
};

// An atom some event reads; -1 stands for a variable a quantifier binds (any object).
using AtomPattern = GroundAtom;

bool matches(const AtomPattern& pattern, const GroundAtom& atom) {
  if (pattern.predicate != atom.predicate || pattern.args.size() != atom.args.size()) return false;
  for (std::size_t i = 0; i < atom.args.size(); ++i) {
    if (pattern.args[i] >= 0 && pattern.args[i] != atom.args[i]) return false;
  }
  return true;
}

class Validator {
 public:
  Validator(const LiftedTemporalTask& task, const TemporalPlan& plan,
            const TemporalValidateOptions& options)
      : t_(task),
        task_(task.task),
        plan_(plan),
        options_(options),
        eval_(task.task),
        view_(task.task, eval_) {}

  TemporalValidationReport run();

 private:
  std::optional<Violation> resolve_steps();
  std::optional<Violation> resolve_arguments(int step, int action);
  std::optional<Violation> check_duration(int step, int durative);
  std::optional<Violation> happening(std::size_t begin, std::size_t end);
  std::optional<Violation> interference(std::size_t begin, std::size_t end, const AtomSet& state);

  // What an event needs to hold: the at-start part of a start (with the static over-all
  // conjuncts, which hold at the start iff they hold throughout), only the at-end part of an
  // end (over-all conditions hold on the open interval, not at its end point).
  const Formula* condition_of(const Event& e) const {
    if (e.type == Event::Type::kTimedLiteral) return nullptr;
    const Formula& pre = task_.actions[e.action].precondition;
    if (e.type == Event::Type::kEnd) return &pre.children.at(2);
    return &pre;
  }
  // The event's effects in `state`; the running-* bookkeeping of the snap compilation is left
  // out: this validator tracks open actions itself.
  void effects_of(const Event& e, const AtomSet& state, std::vector<GroundAtom>& adds,
                  std::vector<GroundAtom>& dels);
  void reads_of(const Event& e, std::vector<AtomPattern>& out) const;
  void collect_reads(const Formula& f, const std::vector<int>& binding,
                     std::vector<AtomPattern>& out) const;
  std::vector<int> binding_of(const Event& e) const {
    return e.step >= 0 ? bindings_[e.step] : std::vector<int>(eval_.max_slots(), -1);
  }
  std::string atom_name(const GroundAtom& g) const { return to_string(task_, g); }

  Violation at_step(Kind kind, int step, double time) const {
    Violation v;
    v.kind = kind;
    v.step = step;
    v.time = time;
    if (step >= 0) {
      v.step_text = plan_.steps[step].to_string();
      v.where = plan_.steps[step].where;
    }
    return v;
  }

  const LiftedTemporalTask& t_;
  const LiftedTask& task_;
  const TemporalPlan& plan_;
  const TemporalValidateOptions& options_;
  FormulaEvaluator eval_;
  AxiomStateView view_;
  std::vector<bool> bookkeeping_;  // per predicate: a running-* atom
  std::vector<Event> events_;
  std::vector<std::vector<int>> bindings_;  // per plan step: parameters bound, the rest -1
  std::vector<int> durative_of_step_;       // index into t_.durative, or -1
  std::vector<int> open_;                   // plan steps of running durative actions
  AtomSet state_;
};

std::optional<Violation> Validator::resolve_arguments(int step, int action) {
  const TemporalStep& s = plan_.steps[step];
  const Action& a = task_.actions[action];
  std::vector<int>& binding = bindings_[step];
  binding.assign(eval_.max_slots(), -1);
  const auto unknown = [&](std::string why) {
    Violation v = at_step(Kind::kUnknownAction, step, s.time);
    v.details = {std::move(why)};
    return v;
  };
  if (s.args.size() != a.parameters.size()) {
    return unknown(fmt::format("{} takes {} argument(s), the step gives {}", s.action,
                               a.parameters.size(), s.args.size()));
  }
  for (std::size_t j = 0; j < s.args.size(); ++j) {
    const int o = task_.find_object(s.args[j]);
    if (o < 0) return unknown("unknown object " + s.args[j]);
    const Variable& parameter = a.parameters[j];
    // objects_of_type, not the declared type: an object declared with two types
    // (build_temporal.cc) fits both.
    const bool fits = std::any_of(parameter.types.begin(), parameter.types.end(), [&](int t) {
      return std::binary_search(task_.objects_of_type[t].begin(), task_.objects_of_type[t].end(),
                                o);
    });
    if (!parameter.types.empty() && !fits) {
      return unknown(fmt::format("argument {} ({}) is of type {}, which {} does not fit", j + 1,
                                 s.args[j], task_.types[task_.objects[o].type].name,
                                 parameter.name));
    }
    binding[parameter.slot] = o;
  }
  return std::nullopt;
}

std::optional<Violation> Validator::check_duration(int step, int durative) {
  const TemporalStep& s = plan_.steps[step];
  const DurativeSchema& schema = t_.durative[durative];
  if (!s.duration) return at_step(Kind::kMissingDuration, step, s.time);
  const auto bound = [&](const std::optional<NumericExpression>& e, double fallback,
                         std::string* missing) -> std::optional<double> {
    if (!e) return fallback;
    GroundAtom application;
    std::vector<int> binding = bindings_[step];
    const auto value = eval_.evaluate(*e, binding, &application);
    if (!value) {
      std::string text = "(" + task_.functions[application.predicate].name;
      for (int a : application.args) text += " " + task_.objects[a].name;
      *missing = text + ")";
    }
    return value;
  };
  std::string missing;
  const auto lo = bound(schema.min_duration, 0, &missing);
  const auto hi = bound(schema.max_duration, kUnbounded, &missing);
  const double d = *s.duration;
  if (!lo || !hi) {
    Violation v = at_step(Kind::kBadDuration, step, s.time);
    v.details = {fmt::format("duration {:.3f}", d),
                 "the duration uses " + missing + ", which :init does not define"};
    return v;
  }
  if (d < *lo - kDurationSlack || d > *hi + kDurationSlack) {
    Violation v = at_step(Kind::kBadDuration, step, s.time);
    v.details = {fmt::format("duration {:.3f}", d),
                 std::isinf(*hi) ? fmt::format("required >= {:.3f}", *lo)
                                 : fmt::format("required in [{:.3f}, {:.3f}]", *lo, *hi)};
    return v;
  }
  return std::nullopt;
}

std::optional<Violation> Validator::resolve_steps() {
  std::unordered_map<std::string, int> durative, instant;
  for (int d = 0; d < static_cast<int>(t_.durative.size()); ++d) durative[t_.durative[d].name] = d;
  for (int a = 0; a < static_cast<int>(task_.actions.size()); ++a) {
    if (t_.role[a] == LiftedTemporalTask::Role::kInstant) instant[task_.actions[a].name] = a;
  }
  bindings_.resize(plan_.steps.size());
  durative_of_step_.assign(plan_.steps.size(), -1);
  for (int s = 0; s < static_cast<int>(plan_.steps.size()); ++s) {
    const TemporalStep& step = plan_.steps[s];
    if (const auto d = durative.find(step.action); d != durative.end()) {
      const DurativeSchema& schema = t_.durative[d->second];
      if (auto v = resolve_arguments(s, schema.start_action)) return v;
      if (auto v = check_duration(s, d->second)) return v;
      durative_of_step_[s] = d->second;
      events_.push_back({Event::Type::kStart, step.time, s, schema.start_action, -1});
      events_.push_back({Event::Type::kEnd, step.time + *step.duration, s, schema.end_action, -1});
    } else if (const auto a = instant.find(step.action); a != instant.end()) {
      if (auto v = resolve_arguments(s, a->second)) return v;
      events_.push_back({Event::Type::kInstant, step.time, s, a->second, -1});
    } else {
      Violation v = at_step(Kind::kUnknownAction, s, step.time);
      v.details = {"the domain has no action " + step.action};
      return v;
    }
  }
  for (int i = 0; i < static_cast<int>(t_.timed_literals.size()); ++i) {
    events_.push_back({Event::Type::kTimedLiteral, t_.timed_literals[i].time, -1, -1, i});
  }
  std::stable_sort(events_.begin(), events_.end(),
                   [](const Event& a, const Event& b) { return a.time < b.time; });
  return std::nullopt;
}

void Validator::effects_of(const Event& e, const AtomSet& state, std::vector<GroundAtom>& adds,
                           std::vector<GroundAtom>& dels) {
  if (e.type == Event::Type::kTimedLiteral) {
    const LiftedTimedLiteral& l = t_.timed_literals[e.literal];
    (l.negated ? dels : adds).push_back(l.atom);
    return;
  }
  std::vector<int> binding = binding_of(e);
  for (const Effect& effect : task_.actions[e.action].effects) {
    if (bookkeeping_[effect.atom.predicate]) continue;
    eval_.search(effect.variables, {}, binding, state, [&] {
      if (eval_.holds(effect.condition, binding, state)) {
        (effect.negated ? dels : adds).push_back(eval_.instantiate(effect.atom, binding));
      }
      return false;
    });
  }
}

void Validator::collect_reads(const Formula& f, const std::vector<int>& binding,
                              std::vector<AtomPattern>& out) const {
  if (f.kind == Formula::Kind::kAtom) {
    AtomPattern p{f.atom.predicate, {}};
    for (const Term& t : f.atom.args)
      p.args.push_back(t.is_variable() ? binding[t.index] : t.index);
    out.push_back(std::move(p));
  }
  for (const Formula& child : f.children) collect_reads(child, binding, out);
}

void Validator::reads_of(const Event& e, std::vector<AtomPattern>& out) const {
  out.clear();
  const Formula* condition = condition_of(e);
  if (condition == nullptr) return;
  const std::vector<int> binding = binding_of(e);
  collect_reads(*condition, binding, out);
  for (const Effect& effect : task_.actions[e.action].effects) {
    collect_reads(effect.condition, binding, out);
  }
  // The over-all condition counts as read at both ends, as POPF orders its threats: a
  // happening that changes it must be at least epsilon before the start or after the end.
  if (e.type == Event::Type::kStart || e.type == Event::Type::kEnd) {
    collect_reads(t_.durative[durative_of_step_[e.step]].over_all, binding, out);
  }
}

// PDDL 2.1 non-interference: within one happening no event may add or delete what another one
// reads, nor add what another one deletes.
std::optional<Violation> Validator::interference(std::size_t begin, std::size_t end,
                                                 const AtomSet& state) {
  if (end - begin < 2) return std::nullopt;
  const std::size_t n = end - begin;
  std::vector<std::vector<GroundAtom>> adds(n), dels(n);
  std::vector<std::vector<AtomPattern>> reads(n);
  for (std::size_t i = 0; i < n; ++i) {
    effects_of(events_[begin + i], state, adds[i], dels[i]);
    reads_of(events_[begin + i], reads[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      std::optional<GroundAtom> clash;
      for (const auto* written : {&adds[i], &dels[i]}) {
        for (const GroundAtom& g : *written) {
          for (const AtomPattern& p : reads[j]) {
            if (!clash && matches(p, g)) clash = g;
          }
        }
      }
      for (const GroundAtom& g : adds[i]) {
        if (!clash && std::find(dels[j].begin(), dels[j].end(), g) != dels[j].end()) clash = g;
      }
      if (!clash) continue;
      const Event& a = events_[begin + i];
      const Event& b = events_[begin + j];
      const Event& first = a.step >= 0 ? a : b;
      const Event& second = &first == &a ? b : a;
      Violation v = at_step(Kind::kMutexHappening, first.step, first.time);
      v.details = {second.step >= 0 ? "interferes with step " + std::to_string(second.step + 1) +
                                          " " + plan_.steps[second.step].to_string()
                                    : "interferes with a timed initial literal",
                   fmt::format("at {:.3f} and {:.3f}, closer than {}", first.time, second.time,
                               options_.tolerance),
                   "on " + atom_name(*clash)};
      return v;
    }
  }
  return std::nullopt;
}

std::optional<Violation> Validator::happening(std::size_t begin, std::size_t end) {
  const AtomSet& current = view_.of(state_);
  // Conditions, in the state before the happening.
  for (std::size_t i = begin; i < end; ++i) {
    const Event& e = events_[i];
    if (e.type == Event::Type::kTimedLiteral) continue;
    if (e.type == Event::Type::kStart) {
      for (int other : open_) {
        if (durative_of_step_[other] == durative_of_step_[e.step] &&
            bindings_[other] == bindings_[e.step]) {
          return at_step(Kind::kSelfOverlap, e.step, e.time);
        }
      }
    }
    std::vector<int> binding = binding_of(e);
    std::vector<std::string> missing =
        explain_false(task_, eval_, *condition_of(e), binding, current);
    if (!missing.empty()) {
      Violation v = at_step(e.type == Event::Type::kStart ? Kind::kStartCondition
                            : e.type == Event::Type::kEnd ? Kind::kEndCondition
                                                          : Kind::kInstantCondition,
                            e.step, e.time);
      v.details = std::move(missing);
      return v;
    }
  }
  if (auto v = interference(begin, end, current)) return v;
  // Effects: conditions on the old state, deletes before adds.
  std::vector<GroundAtom> adds, dels;
  for (std::size_t i = begin; i < end; ++i) {
    const Event& e = events_[i];
    effects_of(e, current, adds, dels);
    if (e.type == Event::Type::kStart) open_.push_back(e.step);
    if (e.type == Event::Type::kEnd) std::erase(open_, e.step);
  }
  for (const GroundAtom& g : dels) state_.erase(g);
  for (GroundAtom& g : adds) state_.insert(std::move(g));
  // Invariants of the actions open across the next interval.
  const AtomSet& after = view_.of(state_);
  for (int step : open_) {
    std::vector<int> binding = bindings_[step];
    std::vector<std::string> missing =
        explain_false(task_, eval_, t_.durative[durative_of_step_[step]].over_all, binding, after);
    if (!missing.empty()) {
      Violation v = at_step(Kind::kInvariant, step, events_[begin].time);
      v.details = std::move(missing);
      return v;
    }
  }
  return std::nullopt;
}

TemporalValidationReport Validator::run() {
  TemporalValidationReport report;
  report.makespan = plan_.makespan();
  bookkeeping_.assign(task_.predicates.size(), false);
  for (const DurativeSchema& schema : t_.durative) {
    // The start snap's last effect adds its running-* atom (build_temporal.cc).
    bookkeeping_[task_.actions[schema.start_action].effects.back().atom.predicate] = true;
  }
  if (auto v = resolve_steps()) {
    report.failure = std::move(v);
    return report;
  }
  state_ = initial_state(task_);
  // Happenings: maximal runs of events closer than the tolerance to the run's first event. The
  // slack keeps 60.001 - 60.000 (a little less than 0.001 in binary) a separate happening.
  const double same = options_.tolerance - 1e-6;
  std::size_t begin = 0;
  while (begin < events_.size()) {
    std::size_t end = begin + 1;
    while (end < events_.size() && events_[end].time - events_[begin].time < same) ++end;
    if (auto v = happening(begin, end)) {
      report.failure = std::move(v);
      return report;
    }
    ++report.happenings;
    begin = end;
  }
  if (options_.check_goal) {
    std::vector<int> binding(eval_.max_slots(), -1);
    std::vector<std::string> missing =
        explain_false(task_, eval_, task_.goal, binding, view_.of(state_));
    if (!missing.empty()) {
      Violation v;
      v.kind = Kind::kUnmetGoal;
      v.time = report.makespan;
      v.details = std::move(missing);
      report.failure = std::move(v);
      return report;
    }
  }
  report.valid = true;
  return report;
}

}  // namespace

const char* to_string(TemporalViolation::Kind kind) {
  switch (kind) {
    case Kind::kUnknownAction:
      return "unknown or inapplicable action";
    case Kind::kMissingDuration:
      return "durative action without a duration";
    case Kind::kBadDuration:
      return "duration violates the duration constraint";
    case Kind::kStartCondition:
      return "at-start condition not satisfied";
    case Kind::kEndCondition:
      return "at-end condition not satisfied";
    case Kind::kInstantCondition:
      return "precondition not satisfied";
    case Kind::kInvariant:
      return "over-all condition violated";
    case Kind::kMutexHappening:
      return "mutex happenings not separated";
    case Kind::kSelfOverlap:
      return "action started again while running";
    case Kind::kUnmetGoal:
      return "goal not satisfied";
  }
  return "?";
}

std::string TemporalValidationReport::format() const {
  if (valid) return fmt::format("VALID: {} happenings, makespan {:.3f}", happenings, makespan);
  std::string out = "INVALID: ";
  if (!failure) return out + "no failure recorded";
  const TemporalViolation& f = *failure;
  out += to_string(f.kind);
  if (f.step >= 0) out += fmt::format(" at step {} {}", f.step + 1, f.step_text);
  out += fmt::format(" (time {:.3f})", f.time);
  for (const auto& d : f.details) out += "\n  " + d;
  if (f.where.known()) out += fmt::format("\n  {}:{}", f.where.file, f.where.line);
  return out;
}

TemporalValidationReport validate_temporal_plan(const LiftedTemporalTask& task,
                                                const TemporalPlan& plan,
                                                const TemporalValidateOptions& options) {
  return Validator(task, plan, options).run();
}

}  // namespace fleetplan::planner::temporal
