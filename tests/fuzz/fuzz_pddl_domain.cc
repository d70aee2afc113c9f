// Fuzzes the domain half of the PDDL front end: parse_domain, then the semantic pass over the
// domain (build_task with the smallest problem that names the domain).
//
// Seeds: the files of domains/ (.ci/fuzz copies them into a scratch corpus at run time).
#include <cstddef>
#include <cstdint>
#include <string>

#include "planner/pddl/front_end.h"
#include "tests/fuzz/fuzz_support.h"

namespace pddl = fleetplan::planner::pddl;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fleetplan::fuzz::expect_only_input_errors([&] {
    const pddl::ast::Domain domain =
        pddl::parse_domain(fleetplan::fuzz::as_text(data, size), "fuzz-domain.pddl");
    // A problem with no objects and a trivially true goal: whatever fails now is the domain's.
    const std::string problem_text =
        "(define (problem fuzz) (:domain " + domain.name.text + ") (:init) (:goal (and)))";
    const pddl::ast::Problem problem = pddl::parse_problem(problem_text, "fuzz-problem.pddl");
    std::vector<fleetplan::planner::Diagnostic> warnings;
    const fleetplan::planner::LiftedTask task = pddl::build_task(domain, problem, {}, &warnings);
    for (const auto& w : warnings) (void)w.format();
    (void)task;
  });
  return 0;
}
