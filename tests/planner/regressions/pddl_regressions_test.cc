// Inputs that crashed or hung the PDDL front end before their fix (issue 6, tests/fuzz): each
// test feeds one and asserts the typed error it gets now, with its position.
#include <gtest/gtest.h>

#include <string>

#include "planner/errors.h"
#include "planner/pddl/front_end.h"

namespace fleetplan::planner {
namespace {

// `depth` nested copies of `open` around `inner`, closed again: "(not (not (p)))".
std::string nested(const std::string& open, int depth, const std::string& inner) {
  std::string s;
  for (int i = 0; i < depth; ++i) s += open;
  s += inner;
  s.append(static_cast<std::size_t>(depth), ')');
  return s;
}

std::string domain_with_precondition(const std::string& precondition) {
  return "(define (domain d) (:predicates (p))\n(:action a :precondition " + precondition +
         " :effect (p)))\n";
}

template <typename F>
SyntaxError syntax_error_of(F&& f) {
  try {
    f();
  } catch (const SyntaxError& e) {
    return e;
  }
  ADD_FAILURE() << "no SyntaxError thrown";
  return SyntaxError(SourceLocation{}, "<none>");
}

// Was: stack overflow in the X3 grammar (AddressSanitizer: stack-overflow) at ~3000 levels.
TEST(PddlRegressions, AbsurdNestingInADomainIsASyntaxError) {
  const std::string text = domain_with_precondition(nested("(and ", 100000, "(p)"));
  const SyntaxError e = syntax_error_of([&] { pddl::parse_domain(text, "deep.pddl"); });
  EXPECT_EQ(e.message(), "parentheses nested deeper than 256 levels");
  // The first '(' too deep: (define is level 1, (:action 2, the 255th (and level 257.
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, static_cast<int>(std::string("(:action a :precondition ").size() +
                                               254 * std::string("(and ").size() + 1));
}

TEST(PddlRegressions, AbsurdNestingInAProblemIsASyntaxError) {
  const std::string text =
      "(define (problem q) (:domain d) (:init)\n(:goal " + nested("(not ", 5000, "(p)") + "))";
  const SyntaxError e = syntax_error_of([&] { pddl::parse_problem(text, "deep.pddl"); });
  EXPECT_EQ(e.message(), "parentheses nested deeper than 256 levels");
  EXPECT_EQ(e.where().line, 2);
}

TEST(PddlRegressions, NestingAtTheLimitStillParsesAndBuilds) {
  // (define, (:action and 253 (and plus the atom: exactly 256 levels.
  const std::string domain = domain_with_precondition(nested("(and ", 253, "(p)"));
  const std::string problem = "(define (problem q) (:domain d) (:init) (:goal (p)))";
  const LiftedTask task = pddl::build_task(domain, "d.pddl", problem, "p.pddl", {}, nullptr);
  ASSERT_EQ(task.actions.size(), 1u);
  EXPECT_EQ(task.actions[0].name, "a");
}

TEST(PddlRegressions, ParenthesesInCommentsDoNotCountAsNesting) {
  const std::string domain = "; " + std::string(1000, '(') + "\n" + domain_with_precondition("(p)");
  EXPECT_NO_THROW(pddl::parse_domain(domain, "comment.pddl"));
}

}  // namespace
}  // namespace fleetplan::planner
