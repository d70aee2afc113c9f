#include "planner/ground/join.h"

#include <algorithm>
#include <set>
#include <tuple>

namespace fleetplan::planner {

const Domain* TypeDomains::get(const std::vector<int>& union_of_types) {
  std::vector<int> key = union_of_types;
  std::sort(key.begin(), key.end());
  key.erase(std::unique(key.begin(), key.end()), key.end());
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second.get();
  auto d = std::make_unique<Domain>();
  d->member.assign(task_.objects.size(), 0);
  for (int t : key) {
    if (t < 0 || t >= static_cast<int>(task_.objects_of_type.size())) continue;
    for (int o : task_.objects_of_type[t]) d->member[o] = 1;
  }
  for (int o = 0; o < static_cast<int>(task_.objects.size()); ++o) {
    if (d->member[o]) d->objects.push_back(o);
  }
  d->everything = d->objects.size() == task_.objects.size();
  const Domain* result = d.get();
  cache_.emplace(std::move(key), std::move(d));
  return result;
}

namespace {

// Builds the plan step by step, tracking which slots are bound.
class PlanBuilder {
 public:
  PlanBuilder(const JoinQuery& q, AtomModel& model) : q_(q), model_(model) {
    bound_.assign(q.domains.size(), false);
    filter_done_.assign(q.filters.size(), false);
  }

  void bind_given(const std::vector<int>& slots) {
    for (int s : slots) {
      if (s >= 0 && s < static_cast<int>(bound_.size())) bound_[s] = true;
    }
    add_ready_filters();
  }

  void add_atom(int atom, JoinStep::Kind kind) {
    JoinStep step;
    step.kind = kind;
    step.item = atom;
    const auto& args = q_.atoms[atom].args;
    std::vector<int> newly;
    for (int pos = 0; pos < static_cast<int>(args.size()); ++pos) {
      const Term& t = args[pos];
      if (!t.is_variable() || bound_[t.index]) {
        step.key_positions.push_back(pos);
        step.key.push_back(t);
      } else if (std::find(newly.begin(), newly.end(), t.index) == newly.end()) {
        step.binds.emplace_back(pos, t.index);
        newly.push_back(t.index);
      } else {
        step.checks.emplace_back(pos, t.index);
      }
    }
    if (kind == JoinStep::Kind::kMatch && !step.key_positions.empty()) {
      step.index = model_.index(q_.atoms[atom].predicate, step.key_positions);
    }
    plan_.steps.push_back(std::move(step));
    for (int s : newly) {
      bound_[s] = true;
      const Domain* d = q_.domains[s];
      if (d && !d->everything) {
        JoinStep check;
        check.kind = JoinStep::Kind::kCheckType;
        check.item = s;
        plan_.steps.push_back(std::move(check));
      }
    }
    add_ready_filters();
  }

  void enumerate(int slot) {
    JoinStep step;
    step.kind = JoinStep::Kind::kEnumerate;
    step.item = slot;
    plan_.steps.push_back(std::move(step));
    bound_[slot] = true;
    add_ready_filters();
  }

  // Greedy choice: fully bound atoms first (pure tests), then the most bound arguments, then the
  // fewest new variables.
  int best_atom(const std::vector<bool>& done) const {
    int best = -1;
    std::tuple<int, int, int> best_score{};
    for (int a = 0; a < static_cast<int>(q_.atoms.size()); ++a) {
      if (done[a]) continue;
      int bound_args = 0;
      std::set<int> unbound;
      for (const auto& t : q_.atoms[a].args) {
        if (!t.is_variable() || bound_[t.index]) {
          ++bound_args;
        } else {
          unbound.insert(t.index);
        }
      }
      std::tuple<int, int, int> score{unbound.empty() ? 1 : 0, bound_args,
                                      -static_cast<int>(unbound.size())};
      if (best < 0 || score > best_score) {
        best = a;
        best_score = score;
      }
    }
    return best;
  }

  bool is_bound(int slot) const { return bound_[slot]; }
  JoinPlan take() { return std::move(plan_); }

 private:
  void add_ready_filters() {
    for (int f = 0; f < static_cast<int>(q_.filters.size()); ++f) {
      if (filter_done_[f]) continue;
      bool ready = true;
      for (const auto& t : q_.filters[f].args) {
        if (t.is_variable() && !bound_[t.index]) ready = false;
      }
      if (!ready) continue;
      filter_done_[f] = true;
      JoinStep step;
      step.kind = JoinStep::Kind::kCheckFilter;
      step.item = f;
      plan_.steps.push_back(std::move(step));
    }
  }

  const JoinQuery& q_;
  AtomModel& model_;
  std::vector<bool> bound_;
  std::vector<bool> filter_done_;
  JoinPlan plan_;
};

}  // namespace

JoinPlan compile_join(const JoinQuery& query, AtomModel& model, int trigger,
                      const std::vector<int>& bound) {
  PlanBuilder builder(query, model);
  builder.bind_given(bound);
  std::vector<bool> done(query.atoms.size(), false);
  if (trigger >= 0) {
    builder.add_atom(trigger, JoinStep::Kind::kUnify);
    done[trigger] = true;
  }
  for (int a; (a = builder.best_atom(done)) >= 0;) {
    builder.add_atom(a, JoinStep::Kind::kMatch);
    done[a] = true;
  }
  // Slots that no atom binds range over their type; the smallest domains go first.
  std::vector<int> rest;
  for (int s = 0; s < static_cast<int>(query.domains.size()); ++s) {
    if (query.domains[s] && !builder.is_bound(s)) rest.push_back(s);
  }
  std::sort(rest.begin(), rest.end(), [&](int a, int b) {
    return query.domains[a]->objects.size() < query.domains[b]->objects.size();
  });
  for (int s : rest) builder.enumerate(s);
  return builder.take();
}

}  // namespace fleetplan::planner
