#include "planner/temporal/temporal_validator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fleetplan::planner::temporal {

namespace {

// Plans print durations with three decimals: accept half a millisecond of rounding.
constexpr double kDurationSlack = 0.0005;

struct Event {
  enum class Type { kStart, kEnd, kInstant, kTimedLiteral };
  Type type = Type::kInstant;
  double time = 0;
  int step = -1;  // plan step, -1 for a timed literal
  OperatorId op = -1;
  int durative = -1;
  int literal = -1;  // index into timed_literals
};

using Violation = TemporalViolation;

std::string literal_name(const GroundTask& task, FactId f, bool negated) {
  return negated ? "(not " + task.facts[f].name + ")" : task.facts[f].name;
}

std::vector<std::string> unmet(const GroundTask& task, const Condition& c,
                               const std::vector<char>& state) {
  std::vector<std::string> out;
  for (FactId f : c.pos) {
    if (!state[f]) out.push_back(literal_name(task, f, false));
  }
  for (FactId f : c.neg) {
    if (state[f]) out.push_back(literal_name(task, f, true));
  }
  return out;
}

class Validator {
 public:
  Validator(const GroundTemporalTask& task, const TemporalPlan& plan,
            const TemporalValidateOptions& options)
      : t_(task), task_(task.task), plan_(plan), options_(options) {}

  TemporalValidationReport run();

 private:
  std::optional<Violation> collect_events();
  std::optional<Violation> happening(std::size_t begin, std::size_t end);
  const Condition* condition_of(const Event& e) const {
    return e.type == Event::Type::kTimedLiteral ? nullptr : &task_.operators[e.op].precondition;
  }
  // Facts an event may add and delete.
  void writes(const Event& e, std::vector<FactId>& adds, std::vector<FactId>& dels) const;
  Violation at_step(Violation::Kind kind, int step, double time) const {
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

  const GroundTemporalTask& t_;
  const GroundTask& task_;
  const TemporalPlan& plan_;
  const TemporalValidateOptions& options_;
  std::vector<Event> events_;
  std::vector<char> state_;
  std::vector<int> open_;  // plan steps of running durative actions
  std::vector<int> durative_of_step_;
};

void Validator::writes(const Event& e, std::vector<FactId>& adds, std::vector<FactId>& dels) const {
  adds.clear();
  dels.clear();
  if (e.type == Event::Type::kTimedLiteral) {
    const GroundTimedLiteral& l = t_.timed_literals[e.literal];
    (l.is_add ? adds : dels).push_back(l.fact);
    return;
  }
  for (const GroundEffect& eff : task_.operators[e.op].effects) {
    (eff.is_add ? adds : dels).push_back(eff.fact);
  }
}

std::optional<Violation> Validator::collect_events() {
  using Kind = Violation::Kind;
  durative_of_step_.assign(plan_.steps.size(), -1);
  for (std::size_t i = 0; i < plan_.steps.size(); ++i) {
    const TemporalStep& step = plan_.steps[i];
    const int s = static_cast<int>(i);
    const std::string name = step.to_string();
    if (const int d = t_.find_durative(name); d >= 0) {
      const GroundDurativeAction& a = t_.actions[d];
      if (!step.duration) return at_step(Kind::kMissingDuration, s, step.time);
      const double duration = *step.duration;
      if (duration < a.min_duration - kDurationSlack ||
          duration > a.max_duration + kDurationSlack) {
        Violation v = at_step(Kind::kBadDuration, s, step.time);
        v.details = {fmt::format("duration {:.3f}", duration),
                     std::isinf(a.max_duration) ? fmt::format("required >= {:.3f}", a.min_duration)
                                                : fmt::format("required in [{:.3f}, {:.3f}]",
                                                              a.min_duration, a.max_duration)};
        return v;
      }
      durative_of_step_[i] = d;
      events_.push_back({Event::Type::kStart, step.time, s, a.start, d, -1});
      events_.push_back({Event::Type::kEnd, step.time + duration, s, a.end, d, -1});
    } else if (const OperatorId op = t_.find_instant(name); op >= 0) {
      events_.push_back({Event::Type::kInstant, step.time, s, op, -1, -1});
    } else {
      Violation v = at_step(Kind::kUnknownAction, s, step.time);
      v.details = {"no ground action " + name +
                   " is reachable (unknown name, wrong arguments or statically false "
                   "condition)"};
      return v;
    }
  }
  for (std::size_t i = 0; i < t_.timed_literals.size(); ++i) {
    events_.push_back(
        {Event::Type::kTimedLiteral, t_.timed_literals[i].time, -1, -1, -1, static_cast<int>(i)});
  }
  std::stable_sort(events_.begin(), events_.end(),
                   [](const Event& a, const Event& b) { return a.time < b.time; });
  return std::nullopt;
}

std::optional<Violation> Validator::happening(std::size_t begin, std::size_t end) {
  using Kind = Violation::Kind;
  // Conditions, in the state before the happening.
  for (std::size_t i = begin; i < end; ++i) {
    const Event& e = events_[i];
    if (e.type == Event::Type::kTimedLiteral) continue;
    if (e.type == Event::Type::kStart && state_[t_.actions[e.durative].running]) {
      return at_step(Kind::kSelfOverlap, e.step, e.time);
    }
    std::vector<std::string> missing = unmet(task_, *condition_of(e), state_);
    if (e.type == Event::Type::kEnd) {
      // The bookkeeping fact is the planner's, not the user's: never report it.
      const std::string running = task_.facts[t_.actions[e.durative].running].name;
      std::erase(missing, running);
    }
    if (!missing.empty()) {
      Violation v = at_step(e.type == Event::Type::kStart ? Kind::kStartCondition
                            : e.type == Event::Type::kEnd ? Kind::kEndCondition
                                                          : Kind::kInstantCondition,
                            e.step, e.time);
      v.details = std::move(missing);
      return v;
    }
  }
  // Interference between simultaneous events.
  std::vector<FactId> adds, dels;
  for (std::size_t i = begin; i < end; ++i) {
    writes(events_[i], adds, dels);
    for (std::size_t j = begin; j < end; ++j) {
      if (i == j) continue;
      const Event& other = events_[j];
      std::optional<FactId> clash;
      if (const Condition* c = condition_of(other)) {
        // PDDL 2.1 non-interference: no event may add or delete what another one reads.
        for (const auto* written : {&adds, &dels}) {
          for (FactId f : *written) {
            if (std::binary_search(c->pos.begin(), c->pos.end(), f) ||
                std::binary_search(c->neg.begin(), c->neg.end(), f)) {
              clash = f;
            }
          }
        }
      }
      std::vector<FactId> other_adds, other_dels;
      writes(other, other_adds, other_dels);
      for (FactId f : adds) {
        if (std::find(other_dels.begin(), other_dels.end(), f) != other_dels.end()) clash = f;
      }
      if (!clash) continue;
      const Event& first = events_[i].step >= 0 ? events_[i] : other;
      const Event& second = &first == &other ? events_[i] : other;
      Violation v = at_step(Kind::kMutexHappening, first.step, first.time);
      v.details = {second.step >= 0 ? "interferes with step " + std::to_string(second.step + 1) +
                                          " " + plan_.steps[second.step].to_string()
                                    : "interferes with a timed initial literal",
                   fmt::format("at {:.3f} and {:.3f}, closer than {}", first.time, second.time,
                               options_.tolerance),
                   "on " + task_.facts[*clash].name};
      return v;
    }
  }
  // Effects: conditions on the old state, deletes before adds.
  const std::vector<char> before = state_;
  std::vector<FactId> to_add, to_delete;
  for (std::size_t i = begin; i < end; ++i) {
    const Event& e = events_[i];
    if (e.type == Event::Type::kTimedLiteral) {
      const GroundTimedLiteral& l = t_.timed_literals[e.literal];
      (l.is_add ? to_add : to_delete).push_back(l.fact);
      continue;
    }
    for (const GroundEffect& eff : task_.operators[e.op].effects) {
      if (!unmet(task_, eff.condition, before).empty()) continue;
      (eff.is_add ? to_add : to_delete).push_back(eff.fact);
    }
    if (e.type == Event::Type::kStart) open_.push_back(e.step);
    if (e.type == Event::Type::kEnd) std::erase(open_, e.step);
  }
  for (FactId f : to_delete) state_[f] = 0;
  for (FactId f : to_add) state_[f] = 1;
  // Invariants of the actions open across the next interval.
  for (int step : open_) {
    const GroundDurativeAction& a = t_.actions[durative_of_step_[step]];
    std::vector<std::string> missing = unmet(task_, a.invariant, state_);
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
  if (task_.num_axiom_layers > 0 || !task_.axioms.empty()) {
    throw UnsupportedFeature({}, "derived predicates in temporal tasks are not supported yet");
  }
  if (auto v = collect_events()) {
    report.failure = std::move(v);
    return report;
  }
  state_.assign(task_.facts.size(), 0);
  for (FactId f : task_.initial_state) state_[f] = 1;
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
    std::vector<std::string> missing = unmet(task_, task_.goal, state_);
    if (!missing.empty()) {
      Violation v;
      v.kind = Violation::Kind::kUnmetGoal;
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
  using Kind = TemporalViolation::Kind;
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

TemporalValidationReport validate_temporal_plan(const GroundTemporalTask& task,
                                                const TemporalPlan& plan,
                                                const TemporalValidateOptions& options) {
  return Validator(task, plan, options).run();
}

}  // namespace fleetplan::planner::temporal
