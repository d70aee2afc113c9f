// Fuzzes the problem half of the PDDL front end: parse_problem, then build_task against the
// bundled domain the problem names in (:domain ...) - so that a mutated problem of domains/X
// still reaches the semantic checks of X's objects, init and goal. An unknown domain name falls
// back to the first bundled domain.
//
// Seeds: the .pddl files of problems/ (.ci/fuzz copies them at run time).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "planner/pddl/front_end.h"
#include "tests/fuzz/fuzz_support.h"

namespace pddl = fleetplan::planner::pddl;
namespace fuzz = fleetplan::fuzz;

namespace {

const pddl::ast::Domain& domain_for(const pddl::ast::Problem& problem) {
  const auto& domains = fuzz::bundled_domains();
  const std::string wanted = fuzz::lower(problem.domain.text);
  for (const auto& d : domains) {
    if (fuzz::lower(d.ast.name.text) == wanted) return d.ast;
  }
  return domains.front().ast;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)fuzz::bundled_domains();  // parse them before the first input, not during it
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::expect_only_input_errors([&] {
    const pddl::ast::Problem problem =
        pddl::parse_problem(fuzz::as_text(data, size), "fuzz-problem.pddl");
    std::vector<fleetplan::planner::Diagnostic> warnings;
    const fleetplan::planner::LiftedTask task =
        pddl::build_task(domain_for(problem), problem, {}, &warnings);
    for (const auto& w : warnings) (void)w.format();
    (void)task;
  });
  return 0;
}
