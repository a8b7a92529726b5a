#include "tabula/planner/plan.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tabula::planner {
namespace {

std::string parse_error(std::string_view text, const std::string& file = "sas_plan") {
  try {
    parse_ipc_plan(text, file);
  } catch (const PlanParseError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FormatStep, WithAndWithoutArguments) {
  EXPECT_EQ(format_step({"push", {"o1", "dir2"}}), "(push o1 dir2)");
  EXPECT_EQ(format_step({"grasp-o1", {}}), "(grasp-o1)");
}

TEST(FormatIpcPlan, GeneralAndUnitCostFooters) {
  const std::vector<PlanStep> steps = {{"push", {"o1", "dir2"}}, {"grasp", {"o1"}}};
  EXPECT_EQ(format_ipc_plan(steps, 4, true),
            "(push o1 dir2)\n(grasp o1)\n; cost = 4 (general cost)\n");
  EXPECT_EQ(format_ipc_plan(steps, 2, false),
            "(push o1 dir2)\n(grasp o1)\n; cost = 2 (unit cost)\n");
  EXPECT_EQ(format_ipc_plan({}, 0, false), "; cost = 0 (unit cost)\n");
}

TEST(ParseIpcPlan, RoundTripsFormattedPlan) {
  const std::vector<PlanStep> steps = {
      {"move", {"rooma", "roomb"}}, {"pick", {"ball1", "roomb", "left"}}, {"handempty", {}}};
  std::optional<Cost> stated;
  EXPECT_EQ(parse_ipc_plan(format_ipc_plan(steps, 17, true), "p", &stated), steps);
  EXPECT_EQ(stated, std::optional<Cost>(17));
}

TEST(ParseIpcPlan, LowerCasesAndToleratesWhitespace) {
  const std::string text = "  ( PUSH   O1\tDir2 )  \r\n\n\t(Grasp O1)\n";
  const std::vector<PlanStep> expected = {{"push", {"o1", "dir2"}}, {"grasp", {"o1"}}};
  EXPECT_EQ(parse_ipc_plan(text), expected);
}

TEST(ParseIpcPlan, IgnoresCommentsAndBlankLines) {
  const std::string text = "; a plan\n\n(a x)\n;; (b y) is commented out\n(c) ; trailing comment\n";
  const std::vector<PlanStep> expected = {{"a", {"x"}}, {"c", {}}};
  std::optional<Cost> stated;
  EXPECT_EQ(parse_ipc_plan(text, "sas_plan", &stated), expected);
  EXPECT_FALSE(stated.has_value());
}

TEST(ParseIpcPlan, ExtractsStatedCostInAnyCaseAndSpacing) {
  std::optional<Cost> stated;
  parse_ipc_plan("(a)\n;COST=12 (unit cost)\n", "f", &stated);
  EXPECT_EQ(stated, std::optional<Cost>(12));
  parse_ipc_plan(";   cost   =   7\n", "f", &stated);
  EXPECT_EQ(stated, std::optional<Cost>(7));
  // A comment about costs that is not a statement of one is just a comment.
  std::optional<Cost> none;
  parse_ipc_plan("; costs are unit here\n(a)\n", "f", &none);
  EXPECT_FALSE(none.has_value());
  // Without a place to store it, the cost is still checked but not stored.
  EXPECT_EQ(parse_ipc_plan("(a)\n; cost = 1 (unit cost)\n").size(), 1U);
}

TEST(ParseIpcPlan, EmptyTextIsEmptyPlan) {
  EXPECT_TRUE(parse_ipc_plan("").empty());
  EXPECT_TRUE(parse_ipc_plan("\n\n; nothing\n").empty());
}

TEST(ParseIpcPlan, ErrorsNameFileAndLine) {
  EXPECT_EQ(parse_error("(a)\n\nmove a b\n", "plan.txt"),
            "plan.txt:3: expected '(action arg ...)'");
  EXPECT_EQ(parse_error("(a)\n(move a b\n"), "sas_plan:2: missing ')'");
  EXPECT_EQ(parse_error("()\n"), "sas_plan:1: empty step '()'");
  EXPECT_EQ(parse_error("(  )\n"), "sas_plan:1: empty step '()'");
  EXPECT_EQ(parse_error("(a (b))\n"), "sas_plan:1: unexpected '(' inside a step");
  EXPECT_EQ(parse_error("(a b) (c d)\n"), "sas_plan:1: unexpected text after ')'");
  EXPECT_EQ(parse_error("0: (a b)\n"), "sas_plan:1: expected '(action arg ...)'");
  EXPECT_EQ(parse_error("(a)\n; cost = twelve\n"),
            "sas_plan:2: expected a non-negative integer after '; cost ='");
  EXPECT_EQ(parse_error("; cost = -3\n"),
            "sas_plan:1: expected a non-negative integer after '; cost ='");
  EXPECT_EQ(parse_error("; cost = 12x\n"),
            "sas_plan:1: expected a non-negative integer after '; cost ='");
  EXPECT_EQ(parse_error("; cost = 99999999999999999999999\n"),
            "sas_plan:1: stated cost 99999999999999999999999 is beyond the 64-bit integer range "
            "(9.2e18)");
}

TEST(PlanSteps, SplitsOperatorNamesAndDropsArtificialOperators) {
  Task task;
  task.operators.resize(3);
  task.operators[0].name = "push o1 dir2";
  task.operators[1].name = "reach-goal";
  task.operators[1].artificial = true;
  task.operators[2].name = "grasp-o1";
  const std::vector<PlanStep> expected = {
      {"push", {"o1", "dir2"}}, {"grasp-o1", {}}, {"push", {"o1", "dir2"}}};
  EXPECT_EQ(plan_steps(task, {0, 1, 2, 0}), expected);
  EXPECT_TRUE(plan_steps(task, {}).empty());
  EXPECT_THROW(plan_steps(task, {3}), std::out_of_range);
}

}  // namespace
}  // namespace tabula::planner
