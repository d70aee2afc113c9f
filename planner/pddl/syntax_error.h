// Turning the grammar's expectation failure into a SyntaxError a person can act on.
#pragma once

#include <cstddef>
#include <string>

#include "planner/errors.h"
#include "planner/pddl/source_text.h"

namespace fleetplan::planner::pddl {

// `offset`: where the grammar failed (before any skipped whitespace); `expected`: the name of
// what it expected there. A missing ')' names the construct it would close, e.g.
// "expected ')' to close (:action move"; at the end of the file it names the top-level
// construct left open and where it was opened.
SyntaxError make_syntax_error(const SourceText& source, std::size_t offset,
                              const std::string& expected);

}  // namespace fleetplan::planner::pddl
