// Compiles a lifted Formula into a disjunction of conjunctive clauses (literals plus
// existential variables), creating derived predicates where a clause cannot say it directly.
//
// The steps follow Fast Downward's normalize.py: negation normal form (implications and
// negations pushed down to the atoms), universal quantifiers replaced by the negation of a new
// derived predicate, disjunctions multiplied out into clauses. Multiplying out can explode
// (a conjunction of n binary disjunctions gives 2^n clauses), so past `max_clauses` the
// widest disjunctive parts become derived predicates of their own instead.
#pragma once

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "planner/lifted_task.h"
#include "planner/normalize/normalized_task.h"

namespace fleetplan::planner {

struct Clause {
  std::vector<Literal> literals;
  std::vector<Variable> variables;  // existentially quantified in this clause
};

class ConditionCompiler {
 public:
  // New predicates and axioms go into `task`.
  ConditionCompiler(NormalizedTask& task, std::size_t max_clauses);

  // `outer` are the variables free in `formula` (action parameters, effect variables).
  // An empty result means "false"; one empty clause means "true".
  std::vector<Clause> compile(const Formula& formula, const std::vector<Variable>& outer);

 private:
  static Formula nnf(const Formula& f, bool negate);
  std::vector<Clause> dnf(const Formula& f);
  std::vector<Clause> conjunction(const Formula& f);
  // A new derived predicate over the free variables of `source`, defined by `clauses`;
  // returns the literal (p free...) that stands for it.
  Literal define_predicate(const std::vector<Clause>& clauses, const Formula& source);
  void collect_scope(const Formula& f);

  NormalizedTask& task_;
  std::size_t max_clauses_;
  std::map<int, Variable> scope_;  // every variable visible while compiling, by slot
  int num_slots_ = 0;
  SourceLocation where_;
};

// The slots occurring free in `f`, ascending.
std::set<int> free_slots(const Formula& f);

// Removes duplicate literals; false when the clause contains a literal and its negation.
bool simplify_clause(Clause& clause);

}  // namespace fleetplan::planner
