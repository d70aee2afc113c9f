#include "planner/errors.h"

#include <gtest/gtest.h>

namespace fleetplan::planner {
namespace {

TEST(FormatDiagnostic, FileLineColumnSourceLineAndCaret) {
  SourceLocation where{"domain.pddl", 3, 5, "  (:action move"};
  EXPECT_EQ(format_diagnostic(where, "error", "expected ')'"),
            "domain.pddl:3:5: error: expected ')'\n    (:action move\n      ^");
}

TEST(FormatDiagnostic, CaretFollowsTabs) {
  SourceLocation where{"p.pddl", 1, 3, "\t\t(x"};
  EXPECT_EQ(format_diagnostic(where, "warning", "w"), "p.pddl:1:3: warning: w\n  \t\t(x\n  \t\t^");
}

TEST(FormatDiagnostic, NoPositionGivesBareMessage) {
  EXPECT_EQ(format_diagnostic({}, "error", "cannot open"), "error: cannot open");
  EXPECT_EQ(format_diagnostic({"a.pddl", 0, 0, ""}, "error", "cannot open"),
            "a.pddl: error: cannot open");
}

TEST(InputError, WhatIsTheFormattedDiagnosticAndPartsStayAccessible) {
  const SyntaxError e({"d.pddl", 2, 1, "(define"}, "expected '('");
  EXPECT_EQ(std::string(e.what()), "d.pddl:2:1: error: expected '('\n  (define\n  ^");
  EXPECT_EQ(e.message(), "expected '('");
  EXPECT_EQ(e.where().line, 2);
  const InputError& base = e;  // every input error is catchable as InputError
  EXPECT_EQ(base.where().file, "d.pddl");
}

}  // namespace
}  // namespace fleetplan::planner
