// System tests of issue 11 item 10: object ids that are not PDDL names, XML text or one line
// (a newline, <script>, &, quotes, a control character) break neither `plan --pddl-out` (whose
// files tabula solve reads back at the same cost) nor `plan --svg` (well-formed XML, no markup
// from an id).
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.hpp"
#include "support/xml_check.hpp"

namespace {

namespace fs = std::filesystem;
using tabula::test::CommandRun;
using tabula::test::slurp;

// Four boxes in a row 0.12 m apart: close enough that the middle ones block each other's
// grasps (so the plan has pushes or an order), with hostile ids. JSON escapes: \n, \", \u0001.
const char* const kScene = R"json({
  "format": "tabula-scene/1",
  "table": {"pose": {"xyz": [0.0, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": [1.0, 1.0]},
  "objects": [
    {"id": "line one\n(grasp o1)\n)", "shape": "box", "size": [0.05, 0.05, 0.06],
     "pose": {"xyz": [-0.18, 0.0, 0.77], "rpy": [0, 0, 0]}},
    {"id": "<script>alert(1)</script>", "shape": "box", "size": [0.05, 0.05, 0.06],
     "pose": {"xyz": [-0.06, 0.0, 0.77], "rpy": [0, 0, 0]}},
    {"id": "fish & \"chips\" 'n' \\ <b>", "shape": "box", "size": [0.05, 0.05, 0.06],
     "pose": {"xyz": [0.06, 0.0, 0.77], "rpy": [0, 0, 0]}},
    {"id": "bell\u0001 ]]> --> é", "shape": "box", "size": [0.05, 0.05, 0.06],
     "pose": {"xyz": [0.18, 0.0, 0.77], "rpy": [0, 0, 0]}}
  ],
  "robot": {"model": "wam", "base": {"xyz": [-0.6, 0.0, 1.071], "rpy": [0, 0, 0]}}
})json";

class HardeningIds : public tabula::test::CliTest {};

TEST_F(HardeningIds, PddlOutFilesReadBackBySolveAtTheSameCost) {
  const std::string scene = write("hostile.json", kScene);
  const CommandRun plan = run("plan --json --pddl-out out '" + scene + "'");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const auto j = nlohmann::json::parse(plan.out);
  ASSERT_EQ(j.at("plan").at("status"), "solved");
  const long long cost = j.at("plan").at("cost").get<long long>();
  EXPECT_GE(cost, 4);  // four grasps at least

  // Each id is one JSON-quoted comment line: the newline, quotes and backslash escaped.
  const std::string problem = slurp(dir_ / "out" / "problem.pddl");
  EXPECT_NE(problem.find("; o0 = \"line one\\n(grasp o1)\\n)\"\n"), std::string::npos) << problem;
  EXPECT_NE(problem.find("; o1 = <script>alert(1)</script>\n"), std::string::npos) << problem;
  EXPECT_NE(problem.find("; o2 = \"fish & \\\"chips\\\" 'n' \\\\ <b>\"\n"), std::string::npos)
      << problem;
  EXPECT_NE(problem.find("; o3 = \"bell\\u0001 ]]> --> é\"\n"), std::string::npos) << problem;
  // No line of the file but comments holds an id's text.
  EXPECT_EQ(problem.find("\n(grasp o1)"), std::string::npos);
  const std::string sas_plan = slurp(dir_ / "out" / "sas_plan");
  EXPECT_NE(sas_plan.find("; o0 = \"line one\\n(grasp o1)\\n)\"\n"), std::string::npos);

  // tabula's own solve reads the files and finds the same optimal cost.
  const CommandRun solve = run("solve --json out/domain.pddl out/problem.pddl");
  ASSERT_EQ(solve.exit_code, 0) << solve.err;
  const auto s = nlohmann::json::parse(solve.out);
  EXPECT_EQ(s.at("status"), "solved");
  EXPECT_EQ(s.at("cost").get<long long>(), cost);
}

TEST_F(HardeningIds, SvgIsWellFormedAndCarriesNoMarkupFromIds) {
  const std::string scene = write("hostile.json", kScene);
  const CommandRun plan = run("plan --svg top.svg '" + scene + "'");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const std::string svg = slurp(dir_ / "top.svg");
  ASSERT_FALSE(svg.empty());
  EXPECT_EQ(tabula::test::xml_problem(svg), "");
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("<b>"), std::string::npos);
  EXPECT_EQ(svg.find('\x01'), std::string::npos);
  EXPECT_NE(svg.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(svg.find("fish &amp; &quot;chips&quot; &apos;n&apos; \\ &lt;b&gt;"), std::string::npos);
  EXPECT_NE(svg.find("bell\xEF\xBF\xBD ]]&gt; --&gt; é"), std::string::npos);
  // With xmllint installed, it agrees.
  if (std::system("command -v xmllint >/dev/null 2>&1") == 0) {
    EXPECT_EQ(std::system(("xmllint --noout '" + (dir_ / "top.svg").string() + "'").c_str()), 0);
  }
}

}  // namespace
