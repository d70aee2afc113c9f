// Helpers shared by the PDDL front end tests: small texts with known line numbers, and catching
// a typed error to assert its message and position.
#pragma once

#include <gtest/gtest.h>

#include <boost/variant/get.hpp>
#include <string>
#include <vector>

#include "planner/errors.h"
#include "planner/pddl/ast.h"
#include "planner/pddl/front_end.h"

namespace fleetplan::planner::pddl::test_util {

// Lines 1-7 of the test domain; the text a test adds starts on line 8.
inline constexpr int kDomainHeaderLines = 7;
inline const std::string kDomainHeader =
    "(define (domain test)\n"
    "  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions\n"
    "   :equality :quantified-preconditions :conditional-effects :derived-predicates "
    ":action-costs)\n"
    "  (:types vehicle place - object truck - vehicle)\n"
    "  (:constants depot - place)\n"
    "  (:predicates (at ?v - vehicle ?p - place) (road ?a ?b - place) (free ?p - place))\n"
    "  (:functions (total-cost) - number (distance ?a ?b - place) - number)\n";

// The test domain with `body` (actions, axioms...) from line 8.
inline std::string domain_with(const std::string& body) {
  return kDomainHeader + body + ")\n";
}

// Lines 1-3 of the test problem; the text a test adds starts on line 4.
inline const std::string kProblemHeader =
    "(define (problem p1) (:domain test)\n"
    "  (:objects t1 - truck a b - place)\n"
    "  (:init (at t1 a) (road a b) (= (total-cost) 0) (= (distance a b) 3))\n";

inline std::string problem_with(const std::string& body) {
  return kProblemHeader + body + ")\n";
}
inline const std::string kSimpleProblem = problem_with("  (:goal (at t1 b))");

// Runs f, which must throw Error; returns the error (or a placeholder after a test failure).
template <typename Error, typename F>
Error catch_error(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
    return Error(SourceLocation{}, "<wrong exception>");
  }
  ADD_FAILURE() << "no exception thrown";
  return Error(SourceLocation{}, "<no exception>");
}

inline SyntaxError domain_syntax_error(const std::string& text) {
  return catch_error<SyntaxError>([&] { parse_domain(text, "d.pddl"); });
}
inline SyntaxError problem_syntax_error(const std::string& text) {
  return catch_error<SyntaxError>([&] { parse_problem(text, "p.pddl"); });
}

inline LiftedTask build(const std::string& domain, const std::string& problem = kSimpleProblem,
                        std::vector<Diagnostic>* warnings = nullptr, bool strict = false) {
  FrontEndOptions options;
  options.strict = strict;
  return build_task(domain, "d.pddl", problem, "p.pddl", options, warnings);
}

template <typename Error>
Error build_error(const std::string& domain, const std::string& problem = kSimpleProblem,
                  bool strict = false) {
  return catch_error<Error>([&] { build(domain, problem, nullptr, strict); });
}

// The alternative T of an AST variant (directly or behind x3::forward_ast), or nullptr.
template <typename T, typename Variant>
const T* node(const Variant& v) {
  if (const T* direct = boost::relaxed_get<T>(&v.get())) return direct;
  if (const auto* fwd = boost::relaxed_get<boost::spirit::x3::forward_ast<T>>(&v.get())) {
    return &fwd->get();
  }
  return nullptr;
}

}  // namespace fleetplan::planner::pddl::test_util
