// The one translation unit that compiles the X3 grammar.
#include "planner/pddl/grammar_def.h"

namespace fleetplan::planner::pddl::grammar {

BOOST_SPIRIT_INSTANTIATE(DomainRule, Iterator, Context)
BOOST_SPIRIT_INSTANTIATE(ProblemRule, Iterator, Context)

DomainRule domain() {
  return domain_rule;
}
ProblemRule problem() {
  return problem_rule;
}

}  // namespace fleetplan::planner::pddl::grammar
