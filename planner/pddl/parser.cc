// parse_domain / parse_problem: run the grammar over the whole text and sort the sections.
#include <boost/spirit/home/x3.hpp>
#include <memory>
#include <string>
#include <string_view>

#include "planner/pddl/front_end.h"
#include "planner/pddl/grammar.h"
#include "planner/pddl/syntax_error.h"

namespace fleetplan::planner::pddl {

namespace {

namespace x3 = boost::spirit::x3;

// The grammar and the semantic pass recurse once per parenthesis, so absurd nesting would
// overflow the stack (issue 6: about 3000 levels did under AddressSanitizer). Real PDDL
// stays below 20; this leaves the later passes, which recurse too, a wide margin.
constexpr int kMaxNesting = 256;

// Throws SyntaxError at the first '(' nested deeper than kMaxNesting (comments skipped).
void check_nesting(const SourceText& source) {
  const std::string_view text = source.text();
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ';') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '(' && ++depth > kMaxNesting) {
      throw SyntaxError(source.location_at(i), "parentheses nested deeper than " +
                                                   std::to_string(kMaxNesting) + " levels");
    } else if (c == ')' && depth > 0) {
      --depth;
    }
  }
}

// Parses `text` with `rule` into `result`; the positions go into `source`.
template <typename Rule, typename Attribute>
void run_grammar(const Rule& rule, SourceText& source, Attribute& result) {
  check_nesting(source);
  const std::string_view text = source.text();
  grammar::ParseState state;
  state.source = &source;
  state.begin = text.data();
  grammar::Iterator first = text.data();
  // Editors on Windows may start the file with a UTF-8 byte order mark.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") first += 3;
  const grammar::Iterator last = text.data() + text.size();
  const bool ok = x3::phrase_parse(first, last, x3::with<grammar::ParseStateTag>(state)[rule],
                                   grammar::skipper, result);
  if (!ok) {
    // The top rules start with an expectation, so every failure is recorded; the fallback
    // only guards against a grammar change that breaks that.
    const std::size_t offset =
        static_cast<std::size_t>((state.failed ? state.error_at : first) - state.begin);
    throw make_syntax_error(source, offset, state.failed ? state.expected : "a PDDL definition");
  }
}

struct DomainSorter {
  ast::Domain& domain;
  void operator()(const ast::Requirements& r) const { domain.requirements.push_back(r); }
  void operator()(const ast::TypesSection& s) const {
    domain.types.insert(domain.types.end(), s.types.begin(), s.types.end());
  }
  void operator()(const ast::ConstantsSection& s) const {
    domain.constants.insert(domain.constants.end(), s.constants.begin(), s.constants.end());
  }
  void operator()(const ast::PredicatesSection& s) const {
    domain.predicates.insert(domain.predicates.end(), s.predicates.begin(), s.predicates.end());
  }
  void operator()(const ast::FunctionsSection& s) const {
    domain.functions.insert(domain.functions.end(), s.functions.begin(), s.functions.end());
  }
  void operator()(const ast::Action& a) const { domain.actions.push_back(a); }
  void operator()(const ast::DurativeAction& a) const { domain.durative_actions.push_back(a); }
  void operator()(const ast::Derived& d) const { domain.derived.push_back(d); }
};

struct ProblemSorter {
  ast::Problem& problem;
  void operator()(const ast::Requirements& r) const { problem.requirements.push_back(r); }
  void operator()(const ast::ObjectsSection& s) const {
    problem.objects.insert(problem.objects.end(), s.objects.begin(), s.objects.end());
  }
  void operator()(const ast::InitSection& s) const {
    problem.init.insert(problem.init.end(), s.elements.begin(), s.elements.end());
  }
  void operator()(const ast::GoalSection& s) const { problem.goal = s; }
  void operator()(const ast::Metric& m) const { problem.metric = m; }
};

}  // namespace

ast::Domain parse_domain(std::string_view text, const std::string& file_name) {
  auto source = std::make_shared<SourceText>(file_name, text);
  ast::DomainText parsed;
  run_grammar(grammar::domain(), *source, parsed);
  ast::Domain domain;
  domain.name = parsed.name;
  for (const auto& section : parsed.sections) boost::apply_visitor(DomainSorter{domain}, section);
  domain.source = std::move(source);
  return domain;
}

ast::Problem parse_problem(std::string_view text, const std::string& file_name) {
  auto source = std::make_shared<SourceText>(file_name, text);
  ast::ProblemText parsed;
  run_grammar(grammar::problem(), *source, parsed);
  ast::Problem problem;
  problem.name = parsed.name;
  problem.domain = parsed.domain;
  for (const auto& section : parsed.sections) {
    boost::apply_visitor(ProblemSorter{problem}, section);
  }
  problem.source = std::move(source);
  return problem;
}

}  // namespace fleetplan::planner::pddl
