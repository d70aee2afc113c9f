#include "planner/validate/plan_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fleetplan::planner {
namespace {

TEST(PlanReader, ReadsStepsCommentsAndBlankLines) {
  const Plan plan = read_plan(
      "; a plan\n"
      "\n"
      "(unstack B c)   ; trailing comment\n"
      "  (put-down b)\n"
      "(noop )\n",
      "p.plan");
  ASSERT_EQ(plan.steps.size(), 3u);
  EXPECT_EQ(plan.steps[0].action, "unstack");
  EXPECT_EQ(plan.steps[0].args, (std::vector<std::string>{"b", "c"}));
  EXPECT_EQ(plan.steps[0].where.line, 3);
  EXPECT_EQ(plan.steps[0].where.column, 1);
  EXPECT_EQ(plan.steps[1].where.line, 4);
  EXPECT_EQ(plan.steps[1].where.column, 3);
  EXPECT_EQ(plan.steps[1].where.file, "p.plan");
  EXPECT_TRUE(plan.steps[2].args.empty());
  EXPECT_EQ(plan.steps[0].to_string(), "(unstack b c)");
  EXPECT_FALSE(plan.stated_cost.has_value());
  EXPECT_EQ(plan.file, "p.plan");
}

TEST(PlanReader, ReadsStatedCost) {
  const Plan unit = read_plan("(a)\n; cost = 10 (unit cost)\n", "p");
  ASSERT_TRUE(unit.stated_cost.has_value());
  EXPECT_DOUBLE_EQ(*unit.stated_cost, 10);
  EXPECT_EQ(unit.stated_cost_where.line, 2);
  const Plan general = read_plan("(a)\n;cost=66.5 (general cost)", "p");
  ASSERT_TRUE(general.stated_cost.has_value());
  EXPECT_DOUBLE_EQ(*general.stated_cost, 66.5);
  // Other comments that mention a cost are not a cost line.
  EXPECT_FALSE(read_plan("; the cost is high\n(a)\n", "p").stated_cost.has_value());
}

TEST(PlanReader, CrlfLinesAndEmptyPlan) {
  const Plan plan = read_plan("(a x)\r\n(b y)\r\n", "p");
  ASSERT_EQ(plan.steps.size(), 2u);
  EXPECT_EQ(plan.steps[1].args, (std::vector<std::string>{"y"}));
  EXPECT_TRUE(read_plan("", "p").steps.empty());
  EXPECT_TRUE(read_plan("; only a comment", "p").steps.empty());
}

SourceLocation syntax_error_at(std::string_view text) {
  try {
    read_plan(text, "bad.plan");
  } catch (const SyntaxError& e) {
    return e.where();
  }
  ADD_FAILURE() << "no SyntaxError for: " << text;
  return {};
}

TEST(PlanReader, SyntaxErrorsPointAtTheProblem) {
  SourceLocation w = syntax_error_at("(a b)\n  (pick-up b\n");
  EXPECT_EQ(w.line, 2);  // the unclosed step's parenthesis
  EXPECT_EQ(w.column, 3);
  EXPECT_EQ(w.file, "bad.plan");
  EXPECT_EQ(w.line_text, "  (pick-up b");

  w = syntax_error_at("(a b)\n(c d) x\n");
  EXPECT_EQ(w.line, 2);
  EXPECT_EQ(w.column, 7);

  w = syntax_error_at("(a (b))");
  EXPECT_EQ(w.line, 1);
  EXPECT_EQ(w.column, 4);

  w = syntax_error_at("\n ( )");
  EXPECT_EQ(w.line, 2);
  EXPECT_EQ(w.column, 2);

  w = syntax_error_at("(a) )");
  EXPECT_EQ(w.column, 5);
}

TEST(PlanReader, TemporalPlanIsUnsupported) {
  EXPECT_THROW(read_plan("0.000: (move a b) [1.000]\n", "t.plan"), UnsupportedFeature);
}

TEST(PlanReader, FileErrors) {
  EXPECT_THROW(read_plan_file("/nonexistent/dir/p.plan"), FileError);
  EXPECT_THROW(read_plan_file(std::filesystem::temp_directory_path().string()), FileError);
  try {
    read_plan_file("/nonexistent/p.plan");
  } catch (const FileError& e) {
    EXPECT_EQ(e.where().file, "/nonexistent/p.plan");
  }
}

TEST(PlanReader, ReadsAFile) {
  const auto path = std::filesystem::temp_directory_path() / "fleetplan_plan_reader_test.plan";
  {
    std::ofstream out(path);
    out << "(move a b)\n; cost = 1 (unit cost)\n";
  }
  const Plan plan = read_plan_file(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(plan.steps.size(), 1u);
  EXPECT_EQ(plan.file, path.string());
  EXPECT_EQ(plan.steps[0].where.file, path.string());
  EXPECT_DOUBLE_EQ(plan.stated_cost.value_or(-1), 1);
}

}  // namespace
}  // namespace fleetplan::planner
