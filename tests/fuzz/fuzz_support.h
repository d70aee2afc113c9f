// What the fuzz targets share: the rule for "expected" exceptions, and the bundled tasks.
//
// A reader fed arbitrary bytes may only answer with the library's typed input errors
// (planner/errors.h: InputError and its subclasses). Anything else - another exception, a
// crash, a hang, a leak, undefined behaviour - is a finding: the exception escapes the fuzz
// entry point and libFuzzer stops with the input that caused it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "planner/errors.h"
#include "planner/lifted_task.h"
#include "planner/pddl/ast.h"

namespace fleetplan::fuzz {

// The fuzzer's bytes as text (PDDL and plans are bytes; no encoding is assumed).
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `f`; an InputError is the reader's correct answer to bad input, everything else
// propagates to libFuzzer.
template <typename F>
void expect_only_input_errors(F&& f) {
  try {
    f();
  } catch (const planner::InputError&) {
    // Expected. what() must still be a usable message.
  }
}

// A domain of the repository's domains/ folder, parsed once.
struct BundledDomain {
  std::string file;
  planner::pddl::ast::Domain ast;
};

// A domain + problem pair of domains/<name>/ and problems/<name>/, built once.
struct BundledTask {
  std::string domain_file;
  std::string problem_file;
  planner::LiftedTask task;
};

// Every domain under <FLEETPLAN_SOURCE_DIR>/domains that the front end accepts.
const std::vector<BundledDomain>& bundled_domains();
// Every pair under domains/ and problems/ that builds; the order is stable (sorted by path).
const std::vector<BundledTask>& bundled_tasks();

// The front end's lower-casing, for matching a problem's (:domain ...) with a parsed domain.
using planner::lower;

}  // namespace fleetplan::fuzz
