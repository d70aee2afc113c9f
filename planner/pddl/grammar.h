// Declarations of the PDDL grammar's top rules (defined in grammar_def.h, instantiated once in
// grammar.cc so that the heavy X3 templates compile in one translation unit).
#pragma once

#include <boost/spirit/home/x3.hpp>
#include <string>

#include "planner/pddl/ast.h"
#include "planner/pddl/source_text.h"

namespace fleetplan::planner::pddl::grammar {

namespace x3 = boost::spirit::x3;

using Iterator = const char*;

// Whitespace and `;` comments up to the end of the line.
inline const auto skipper = x3::space | (x3::lit(';') >> *(x3::char_ - x3::eol));
using Skipper = std::remove_cv_t<decltype(skipper)>;

// What the rules share while parsing: where positions go, and the first expectation failure
// (recorded by the top rules' on_error).
struct ParseState {
  SourceText* source = nullptr;
  Iterator begin = nullptr;
  bool failed = false;
  Iterator error_at = nullptr;
  std::string expected;  // the failed rule's name, e.g. "')'" or "a formula"
};
struct ParseStateTag;

using PhraseContext = x3::phrase_parse_context<Skipper>::type;
using Context = x3::context<ParseStateTag, ParseState, PhraseContext>;

struct DomainClass;
struct ProblemClass;
using DomainRule = x3::rule<DomainClass, ast::DomainText>;
using ProblemRule = x3::rule<ProblemClass, ast::ProblemText>;
BOOST_SPIRIT_DECLARE(DomainRule, ProblemRule)

DomainRule domain();
ProblemRule problem();

}  // namespace fleetplan::planner::pddl::grammar
