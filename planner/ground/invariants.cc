#include "planner/ground/invariants.h"

#include <fmt/core.h>

#include <algorithm>
#include <deque>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

namespace fleetplan::planner {

namespace {

// An add effect that an invariant covers: the effect and the invariant instance it adds to.
struct CoveredAdd {
  const NormalEffect* effect;
  std::vector<Term> parameters;
};

bool contains(const std::vector<Literal>& literals, int predicate, const std::vector<Term>& args) {
  return std::any_of(literals.begin(), literals.end(), [&](const Literal& l) {
    return l.kind == Literal::Kind::kAtom && !l.negated && l.predicate == predicate &&
           l.args == args;
  });
}

bool is_subset(const std::vector<Literal>& small, const std::vector<Literal>& large) {
  return std::all_of(small.begin(), small.end(), [&](const Literal& l) {
    return std::find(large.begin(), large.end(), l) != large.end();
  });
}

bool uses_slot(const std::vector<Term>& args, int slot) {
  return std::find(args.begin(), args.end(), Term::variable(slot)) != args.end();
}

// Terms made equal by unification: variables join classes; two different objects never do.
class Substitution {
 public:
  Term find(Term t) {
    while (true) {
      const auto it = parent_.find(t);
      if (it == parent_.end() || it->second == t) return t;
      t = it->second;
    }
  }
  bool unify(Term a, Term b) {
    a = find(a);
    b = find(b);
    if (a == b) return true;
    if (!a.is_variable() && !b.is_variable()) return false;
    if (a.is_variable()) {
      parent_[a] = b;
    } else {
      parent_[b] = a;
    }
    return true;
  }
  bool unify_all(const std::vector<Term>& a, const std::vector<Term>& b) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!unify(a[i], b[i])) return false;
    }
    return true;
  }
  std::vector<Term> apply(const std::vector<Term>& args) {
    std::vector<Term> out;
    for (const Term& t : args) out.push_back(find(t));
    return out;
  }

 private:
  struct Less {
    bool operator()(const Term& a, const Term& b) const {
      return std::tie(a.kind, a.index) < std::tie(b.kind, b.index);
    }
  };
  std::map<Term, Term, Less> parent_;
};

Invariant canonical(Invariant inv) {
  std::sort(inv.parts.begin(), inv.parts.end());
  if (inv.parts.empty() || inv.num_parameters == 0) return inv;
  // Rename the parameters so that the first part binds them in argument order: equal
  // invariants then compare equal whatever order refinement found their parts in.
  const std::vector<int>& first = inv.parts.front().order;
  std::vector<int> by_position(first.size());
  std::iota(by_position.begin(), by_position.end(), 0);
  std::sort(by_position.begin(), by_position.end(),
            [&](int a, int b) { return first[a] < first[b]; });
  std::vector<int> rank(first.size());
  for (std::size_t r = 0; r < by_position.size(); ++r) rank[by_position[r]] = static_cast<int>(r);
  for (auto& part : inv.parts) {
    std::vector<int> order(part.order.size());
    for (std::size_t i = 0; i < part.order.size(); ++i) order[rank[i]] = part.order[i];
    part.order = std::move(order);
  }
  return inv;
}

class Synthesizer {
 public:
  Synthesizer(const NormalizedTask& task, const InvariantOptions& options)
      : task_(task), options_(options), adders_(task.predicates.size()) {
    for (std::size_t a = 0; a < task.actions.size(); ++a) {
      for (const auto& e : task.actions[a].effects) {
        if (!e.negated) adders_[e.predicate].push_back(static_cast<int>(a));
      }
    }
    for (auto& list : adders_) list.erase(std::unique(list.begin(), list.end()), list.end());
  }

  std::vector<Invariant> run(InvariantStatistics& stats) {
    for (std::size_t p = 0; p < task_.predicates.size(); ++p) {
      if (!fluent(static_cast<int>(p))) continue;
      const int arity = task_.predicates[p].arity;
      for (int counted = -1; counted < arity; ++counted) {
        InvariantPart part{static_cast<int>(p), {}, counted};
        for (int j = 0; j < arity; ++j) {
          if (j != counted) part.order.push_back(j);
        }
        push(Invariant{static_cast<int>(part.order.size()), {part}});
      }
    }
    std::vector<Invariant> proved;
    while (!queue_.empty()) {
      const Invariant inv = std::move(queue_.front());
      queue_.pop_front();
      if (check(inv)) proved.push_back(inv);
    }
    stats.candidates = seen_.size();
    stats.proved = proved.size();
    stats.candidate_limit_reached = limit_reached_;
    return proved;
  }

 private:
  bool fluent(int p) const {
    const auto& pred = task_.predicates[p];
    return !pred.is_static && !pred.is_derived;
  }

  void push(Invariant inv) {
    if (seen_.size() >= options_.max_candidates) {
      limit_reached_ = true;
      return;
    }
    inv = canonical(std::move(inv));
    if (seen_.insert(inv).second) queue_.push_back(std::move(inv));
  }

  static const InvariantPart* part_of(const Invariant& inv, int predicate) {
    for (const auto& part : inv.parts) {
      if (part.predicate == predicate) return &part;
    }
    return nullptr;
  }

  static std::vector<Term> parameters(const InvariantPart& part, const std::vector<Term>& args) {
    std::vector<Term> values;
    for (int position : part.order) values.push_back(args[position]);
    return values;
  }

  static bool violates_inequality(const NormalAction& action, Substitution& s) {
    return std::any_of(action.precondition.begin(), action.precondition.end(),
                       [&](const Literal& l) {
                         return l.kind == Literal::Kind::kEquals && l.negated &&
                                s.find(l.args[0]) == s.find(l.args[1]);
                       });
  }

  // Does the precondition rule out every binding that the unifier stands for? Either by an
  // inequality, or by requiring two atoms of one instance of the invariant: by induction the
  // invariant holds before the action, so such a binding never applies.
  static bool excluded(const Invariant& inv, const NormalAction& action, Substitution& s) {
    if (violates_inequality(action, s)) return true;
    std::vector<std::pair<const InvariantPart*, std::vector<Term>>> required;
    for (const auto& l : action.precondition) {
      if (l.kind != Literal::Kind::kAtom || l.negated) continue;
      if (const InvariantPart* part = part_of(inv, l.predicate)) {
        required.emplace_back(part, s.apply(l.args));
      }
    }
    for (std::size_t i = 0; i < required.size(); ++i) {
      for (std::size_t j = i + 1; j < required.size(); ++j) {
        const auto& [p, a] = required[i];
        const auto& [q, b] = required[j];
        if (parameters(*p, a) != parameters(*q, b)) continue;
        // The same instance; excluded only if the two atoms differ under every binding.
        if (p == q) {
          Substitution t = s;
          if (t.unify_all(a, b) && !violates_inequality(action, t)) continue;
        }
        return true;
      }
    }
    return false;
  }

  // Can the two adds hit one instance with two different atoms, for a binding under which the
  // precondition may hold? As in Fast Downward, a binding that makes an added atom one the
  // precondition requires does not count: that add changes nothing.
  static bool too_heavy(const Invariant& inv, const NormalAction& action, const CoveredAdd& x,
                        const CoveredAdd& y) {
    Substitution s;
    if (!s.unify_all(x.parameters, y.parameters) || excluded(inv, action, s)) return false;
    const auto& pre = action.precondition;
    const std::vector<Term> xa = s.apply(x.effect->args);
    const std::vector<Term> ya = s.apply(y.effect->args);
    if (x.effect->predicate == y.effect->predicate && xa == ya) return false;
    for (const auto& l : pre) {
      if (l.kind != Literal::Kind::kAtom || l.negated) continue;
      const std::vector<Term> la = s.apply(l.args);
      if ((l.predicate == x.effect->predicate && la == xa) ||
          (l.predicate == y.effect->predicate && la == ya)) {
        return false;
      }
    }
    return true;
  }

  // Is `del` sure to happen when `add` does, and is its atom sure to be true before?
  static bool can_balance(const Invariant& inv, const NormalAction& action, const NormalEffect& add,
                          const NormalEffect& del) {
    if (!contains(action.precondition, del.predicate, del.args) &&
        !contains(add.condition, del.predicate, del.args)) {
      return false;
    }
    if (!is_subset(del.condition, add.condition)) return false;
    // An add of the same atom would win over the delete, and keep the atom true.
    for (const auto& other : action.effects) {
      if (other.negated || &other == &add || other.predicate != del.predicate) continue;
      Substitution s;
      if (s.unify_all(other.args, del.args) && !excluded(inv, action, s)) return false;
    }
    for (const auto& v : del.variables) {
      if (!uses_slot(del.args, v.slot)) continue;
      const bool shared = std::any_of(add.variables.begin(), add.variables.end(),
                                      [&](const Variable& w) { return w.slot == v.slot; });
      if (!shared) return false;
    }
    return true;
  }

  bool check(const Invariant& inv) {
    std::vector<int> actions;
    for (const auto& part : inv.parts) {
      actions.insert(actions.end(), adders_[part.predicate].begin(), adders_[part.predicate].end());
    }
    std::sort(actions.begin(), actions.end());
    actions.erase(std::unique(actions.begin(), actions.end()), actions.end());
    for (int a : actions) {
      if (!check_action(inv, task_.actions[a])) return false;
    }
    return true;
  }

  bool check_action(const Invariant& inv, const NormalAction& action) {
    std::vector<CoveredAdd> adds;
    for (const auto& e : action.effects) {
      const InvariantPart* part = e.negated ? nullptr : part_of(inv, e.predicate);
      if (!part) continue;
      // A quantified variable in the counted position adds several atoms of one instance.
      if (part->counted >= 0 && e.args[part->counted].is_variable()) {
        const int slot = e.args[part->counted].index;
        for (const auto& v : e.variables) {
          if (v.slot == slot) return false;
        }
      }
      adds.push_back({&e, parameters(*part, e.args)});
    }
    // Too heavy: two different atoms added to one instance.
    for (std::size_t i = 0; i < adds.size(); ++i) {
      for (std::size_t j = i + 1; j < adds.size(); ++j) {
        if (too_heavy(inv, action, adds[i], adds[j])) return false;
      }
    }
    bool proved = true;
    for (const auto& add : adds) {
      const NormalEffect& e = *add.effect;
      // Adding an atom that is already true changes no count.
      if (contains(action.precondition, e.predicate, e.args) ||
          contains(e.condition, e.predicate, e.args)) {
        continue;
      }
      if (!balanced(inv, action, add)) {
        // Refine on every unbalanced add, not only the first: a delete may fail to balance
        // only for bindings that a part found through another add rules out (Blocksworld's
        // (stack ?x ?x) needs (holding ?x) in the invariant to be excluded).
        refine(inv, action, add);
        proved = false;
      }
    }
    return proved;
  }

  bool balanced(const Invariant& inv, const NormalAction& action, const CoveredAdd& add) const {
    for (const auto& d : action.effects) {
      const InvariantPart* part = d.negated ? part_of(inv, d.predicate) : nullptr;
      if (part && parameters(*part, d.args) == add.parameters &&
          can_balance(inv, action, *add.effect, d)) {
        return true;
      }
    }
    return false;
  }

  // Each delete effect that balances `add` in the invariant extended by its predicate gives one
  // larger candidate per way of binding the parameters to its arguments. Whether it balances is
  // asked of the larger candidate, not of `inv`: the new part may be what rules out a binding
  // (in Peg Solitaire, {(free ?0)} refined by (not (occupied ?from)): the add (occupied ?to)
  // only fails to undo that delete because (occupied ?from) and (free ?to), both required, are
  // one instance of {(free ?0) (occupied ?0)} when ?from = ?to).
  void refine(const Invariant& inv, const NormalAction& action, const CoveredAdd& add) {
    const int k = inv.num_parameters;
    for (const auto& d : action.effects) {
      if (!d.negated || !fluent(d.predicate) || part_of(inv, d.predicate)) continue;
      const int arity = static_cast<int>(d.args.size());
      if (arity < k || arity > k + 1) continue;
      std::vector<int> order(k, -1);
      std::vector<char> used(arity, 0);
      bind(inv, action, add, d, 0, order, used);
    }
  }

  void bind(const Invariant& inv, const NormalAction& action, const CoveredAdd& add,
            const NormalEffect& d, std::size_t i, std::vector<int>& order,
            std::vector<char>& used) {
    const std::vector<Term>& values = add.parameters;
    if (i == values.size()) {
      InvariantPart part{d.predicate, order, -1};
      for (std::size_t j = 0; j < used.size(); ++j) {
        if (!used[j]) part.counted = static_cast<int>(j);
      }
      Invariant larger = inv;
      larger.parts.push_back(std::move(part));
      if (can_balance(larger, action, *add.effect, d)) push(std::move(larger));
      return;
    }
    for (std::size_t j = 0; j < d.args.size(); ++j) {
      if (used[j] || !(d.args[j] == values[i])) continue;
      used[j] = 1;
      order[i] = static_cast<int>(j);
      bind(inv, action, add, d, i + 1, order, used);
      used[j] = 0;
    }
  }

  const NormalizedTask& task_;
  const InvariantOptions& options_;
  std::vector<std::vector<int>> adders_;  // predicate -> actions with an add effect on it
  std::set<Invariant> seen_;
  std::deque<Invariant> queue_;
  bool limit_reached_ = false;
};

}  // namespace

std::vector<Invariant> find_invariants(const NormalizedTask& task, const InvariantOptions& options,
                                       InvariantStatistics* stats) {
  InvariantStatistics local;
  return Synthesizer(task, options).run(stats ? *stats : local);
}

std::string to_string(const NormalizedTask& task, const Invariant& invariant) {
  std::string out = "{";
  for (const auto& part : invariant.parts) {
    if (out.size() > 1) out += ' ';
    out += '(' + task.predicates[part.predicate].name;
    for (int j = 0; j < task.predicates[part.predicate].arity; ++j) {
      const auto it = std::find(part.order.begin(), part.order.end(), j);
      out +=
          it == part.order.end() ? std::string(" *") : fmt::format(" ?{}", it - part.order.begin());
    }
    out += ')';
  }
  return out + '}';
}

}  // namespace fleetplan::planner
