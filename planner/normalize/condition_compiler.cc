#include "planner/normalize/condition_compiler.h"

#include <algorithm>

namespace fleetplan::planner {

namespace {

using Kind = Formula::Kind;

Formula make(Kind kind, std::vector<Formula> children, const Formula& like) {
  Formula f;
  f.kind = kind;
  f.children = std::move(children);
  f.where = like.where;
  return f;
}

void collect_free(const Formula& f, std::set<int>& bound, std::set<int>& out) {
  auto add_terms = [&](const std::vector<Term>& terms) {
    for (const auto& t : terms) {
      if (t.is_variable() && !bound.count(t.index)) out.insert(t.index);
    }
  };
  switch (f.kind) {
    case Kind::kAtom:
      add_terms(f.atom.args);
      return;
    case Kind::kEquals:
      add_terms(f.terms);
      return;
    case Kind::kExists:
    case Kind::kForall: {
      std::vector<int> added;
      for (const auto& v : f.variables) {
        if (bound.insert(v.slot).second) added.push_back(v.slot);
      }
      for (const auto& c : f.children) collect_free(c, bound, out);
      for (int s : added) bound.erase(s);
      return;
    }
    default:
      for (const auto& c : f.children) collect_free(c, bound, out);
  }
}

}  // namespace

std::set<int> free_slots(const Formula& f) {
  std::set<int> bound, out;
  collect_free(f, bound, out);
  return out;
}

bool simplify_clause(Clause& clause) {
  // Sorting puts duplicates next to each other and a literal right before its negation; goals
  // with thousands of atoms make anything quadratic here noticeable.
  auto& lits = clause.literals;
  auto key = [](const Literal& l) {
    std::vector<int> k{static_cast<int>(l.kind), l.predicate};
    for (const auto& t : l.args) {
      k.push_back(static_cast<int>(t.kind));
      k.push_back(t.index);
    }
    return k;
  };
  std::vector<std::pair<std::vector<int>, std::size_t>> order;
  for (std::size_t i = 0; i < lits.size(); ++i) {
    auto k = key(lits[i]);
    k.push_back(lits[i].negated ? 1 : 0);
    order.emplace_back(std::move(k), i);
  }
  std::sort(order.begin(), order.end());
  std::vector<Literal> unique;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i > 0 && order[i].first == order[i - 1].first) continue;
    const Literal& l = lits[order[i].second];
    if (!unique.empty() && l.negated && !unique.back().negated && unique.back().kind == l.kind &&
        unique.back().predicate == l.predicate && unique.back().args == l.args) {
      return false;
    }
    unique.push_back(l);
  }
  lits = std::move(unique);
  return true;
}

ConditionCompiler::ConditionCompiler(NormalizedTask& task, std::size_t max_clauses)
    : task_(task), max_clauses_(std::max<std::size_t>(max_clauses, 1)) {}

void ConditionCompiler::collect_scope(const Formula& f) {
  for (const auto& v : f.variables) {
    scope_[v.slot] = v;
    num_slots_ = std::max(num_slots_, v.slot + 1);
  }
  auto note_terms = [&](const std::vector<Term>& terms) {
    for (const auto& t : terms) {
      if (t.is_variable()) num_slots_ = std::max(num_slots_, t.index + 1);
    }
  };
  note_terms(f.atom.args);
  note_terms(f.terms);
  for (const auto& c : f.children) collect_scope(c);
}

std::vector<Clause> ConditionCompiler::compile(const Formula& formula,
                                               const std::vector<Variable>& outer) {
  scope_.clear();
  num_slots_ = 0;
  for (const auto& v : outer) {
    scope_[v.slot] = v;
    num_slots_ = std::max(num_slots_, v.slot + 1);
  }
  collect_scope(formula);
  where_ = formula.where;
  std::vector<Clause> clauses = dnf(nnf(formula, false));
  std::vector<Clause> kept;
  for (auto& c : clauses) {
    if (simplify_clause(c)) kept.push_back(std::move(c));
  }
  return kept;
}

Formula ConditionCompiler::nnf(const Formula& f, bool negate) {
  switch (f.kind) {
    case Kind::kTrue:
    case Kind::kFalse: {
      Formula r = f;
      if (negate) r.kind = f.kind == Kind::kTrue ? Kind::kFalse : Kind::kTrue;
      return r;
    }
    case Kind::kAtom:
    case Kind::kEquals:
      return negate ? make(Kind::kNot, {f}, f) : f;
    case Kind::kNot:
      return nnf(f.children.at(0), !negate);
    case Kind::kAnd:
    case Kind::kOr: {
      std::vector<Formula> children;
      for (const auto& c : f.children) children.push_back(nnf(c, negate));
      const bool is_and = (f.kind == Kind::kAnd) != negate;
      return make(is_and ? Kind::kAnd : Kind::kOr, std::move(children), f);
    }
    case Kind::kImply: {
      // a -> b  ==  (not a) or b;  not (a -> b)  ==  a and (not b)
      Formula a = nnf(f.children.at(0), !negate);
      Formula b = nnf(f.children.at(1), negate);
      return make(negate ? Kind::kAnd : Kind::kOr, {std::move(a), std::move(b)}, f);
    }
    case Kind::kExists:
    case Kind::kForall: {
      const bool is_exists = (f.kind == Kind::kExists) != negate;
      Formula r =
          make(is_exists ? Kind::kExists : Kind::kForall, {nnf(f.children.at(0), negate)}, f);
      r.variables = f.variables;
      return r;
    }
  }
  return f;
}

std::vector<Clause> ConditionCompiler::dnf(const Formula& f) {
  switch (f.kind) {
    case Kind::kTrue:
      return {Clause{}};
    case Kind::kFalse:
      return {};
    case Kind::kAtom:
      return {Clause{{Literal::atom(f.atom.predicate, f.atom.args)}, {}}};
    case Kind::kEquals:
    case Kind::kNot: {
      const bool negated = f.kind == Kind::kNot;
      const Formula& inner = negated ? f.children.at(0) : f;
      if (inner.kind == Kind::kAtom) {
        return {Clause{{Literal::atom(inner.atom.predicate, inner.atom.args, negated)}, {}}};
      }
      const Term a = inner.terms.at(0), b = inner.terms.at(1);
      // Equalities that need no objects to decide are decided here.
      const bool same = a == b;
      const bool both_objects = !a.is_variable() && !b.is_variable();
      if (same || both_objects)
        return (same != negated) ? std::vector<Clause>{Clause{}} : std::vector<Clause>{};
      return {Clause{{Literal::equals(a, b, negated)}, {}}};
    }
    case Kind::kOr: {
      std::vector<Clause> out;
      for (const auto& c : f.children) {
        for (auto& clause : dnf(c)) out.push_back(std::move(clause));
      }
      return out;
    }
    case Kind::kAnd:
      return conjunction(f);
    case Kind::kExists: {
      std::vector<Clause> out = dnf(f.children.at(0));
      for (auto& c : out)
        c.variables.insert(c.variables.end(), f.variables.begin(), f.variables.end());
      return out;
    }
    case Kind::kForall: {
      // forall x: phi  ==  not (exists x: not phi); the existential becomes an axiom.
      Formula body = make(Kind::kExists, {nnf(f.children.at(0), true)}, f);
      body.variables = f.variables;
      Literal l = define_predicate(dnf(body), f);
      l.negated = true;
      return {Clause{{l}, {}}};
    }
    case Kind::kImply:
      break;  // nnf removed it
  }
  return dnf(nnf(f, false));
}

std::vector<Clause> ConditionCompiler::conjunction(const Formula& f) {
  std::vector<std::vector<Clause>> parts;
  for (const auto& c : f.children) {
    parts.push_back(dnf(c));
    if (parts.back().empty()) return {};  // one false conjunct
  }
  auto product_size = [&] {
    double n = 1;
    for (const auto& p : parts) n *= static_cast<double>(p.size());
    return n;
  };
  while (product_size() > static_cast<double>(max_clauses_)) {
    // Replace the widest disjunction by a derived predicate.
    std::size_t widest = 0;
    for (std::size_t i = 1; i < parts.size(); ++i) {
      if (parts[i].size() > parts[widest].size()) widest = i;
    }
    Literal l = define_predicate(parts[widest], f.children[widest]);
    parts[widest] = {Clause{{l}, {}}};
  }
  std::vector<Clause> out{Clause{}};
  for (const auto& part : parts) {
    if (part.size() == 1) {  // the common case: extend in place, no copies
      for (auto& c : out) {
        c.literals.insert(c.literals.end(), part[0].literals.begin(), part[0].literals.end());
        c.variables.insert(c.variables.end(), part[0].variables.begin(), part[0].variables.end());
      }
      continue;
    }
    std::vector<Clause> next;
    next.reserve(out.size() * part.size());
    for (const auto& left : out) {
      for (const auto& right : part) {
        Clause c = left;
        c.literals.insert(c.literals.end(), right.literals.begin(), right.literals.end());
        c.variables.insert(c.variables.end(), right.variables.begin(), right.variables.end());
        next.push_back(std::move(c));
      }
    }
    out = std::move(next);
  }
  std::vector<Clause> kept;
  for (auto& c : out) {
    if (simplify_clause(c)) kept.push_back(std::move(c));
  }
  return kept;
}

Literal ConditionCompiler::define_predicate(const std::vector<Clause>& clauses,
                                            const Formula& source) {
  const std::set<int> free = free_slots(source);
  NormalPredicate p;
  p.name = "new-axiom@" + std::to_string(task_.predicates.size());
  p.arity = static_cast<int>(free.size());
  p.is_derived = true;
  const int index = static_cast<int>(task_.predicates.size());
  task_.predicates.push_back(p);

  std::vector<Term> head;
  std::vector<Variable> head_variables;
  for (int slot : free) {
    head.push_back(Term::variable(slot));
    auto it = scope_.find(slot);
    if (it != scope_.end()) {
      head_variables.push_back(it->second);
    } else {
      head_variables.push_back(Variable{"?_" + std::to_string(slot), slot, {0}});
    }
  }
  for (const auto& c : clauses) {
    NormalAxiom ax;
    ax.predicate = index;
    ax.head_args = head;
    ax.variables = head_variables;
    ax.variables.insert(ax.variables.end(), c.variables.begin(), c.variables.end());
    ax.body = c.literals;
    ax.num_variables = num_slots_;
    ax.where = source.where.known() ? source.where : where_;
    task_.axioms.push_back(std::move(ax));
  }
  return Literal::atom(index, head);
}

}  // namespace fleetplan::planner
