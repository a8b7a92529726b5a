// System tests of `tabula plan` and `tabula generate`: the built binary on the bundled scenes.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;

using tabula::test::CommandRun;
using tabula::test::slurp;

std::string scene_path(const std::string& name) { return tabula::test::bundled_scene_path(name); }

class PlanCli : public tabula::test::CliTest {};

TEST_F(PlanCli, JsonHasObjectsFactsPlanAndTimings) {
  const CommandRun r = run("plan --json --actions paper '" + scene_path("paper_fig1.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("format"), "tabula-plan/1");
  ASSERT_EQ(j.at("objects").size(), 7u);
  const auto& o0 = j.at("objects")[0];
  EXPECT_EQ(o0.at("name"), "o0");
  EXPECT_EQ(o0.at("id"), "obj0");
  ASSERT_EQ(o0.at("pushes").size(), 4u);
  for (const auto& push : o0.at("pushes")) {
    const auto& v = push.at("vector");
    ASSERT_EQ(v.size(), 3u);
    EXPECT_NEAR(std::hypot(v[0].get<double>(), v[1].get<double>()), 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(v[2].get<double>(), 0.0);
  }
  EXPECT_EQ(j.at("plan").at("status"), "solved");
  EXPECT_EQ(j.at("plan").at("optimal"), true);
  // Every object is removed exactly once: 7 grasps.
  int grasps = 0;
  long cost = 0;
  for (const auto& step : j.at("plan").at("steps")) {
    grasps += step.at("action") == "grasp" ? 1 : 0;
    cost += step.at("cost").get<long>();
  }
  EXPECT_EQ(grasps, 7);
  EXPECT_EQ(cost, j.at("plan").at("cost").get<long>());
  EXPECT_FALSE(j.at("facts").empty());
  for (const char* t : {"load", "predicates", "planning"}) EXPECT_GE(j.at("timings_ms").at(t), 0.0);
}

TEST_F(PlanCli, WrittenPddlSolvesToTheSameCostLiftedAndGrounded) {
  const CommandRun r = run("plan --json --pddl-out lifted '" + scene_path("paper_fig1.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const long cost = nlohmann::json::parse(r.out).at("plan").at("cost").get<long>();
  const CommandRun g = run("plan --pddl-out grounded --grounded '" + scene_path("paper_fig1.json") + "'");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  for (const char* form : {"lifted", "grounded"}) {
    const std::string d = (dir_ / form / "domain.pddl").string();
    const std::string p = (dir_ / form / "problem.pddl").string();
    const CommandRun s = run("solve --json --validate '" + d + "' '" + p + "' --plan-file ''");
    ASSERT_EQ(s.exit_code, 0) << form << ": " << s.err;
    EXPECT_EQ(nlohmann::json::parse(s.out).at("cost").get<long>(), cost) << form;
    EXPECT_NE(slurp(dir_ / form / "sas_plan").find("; cost = " + std::to_string(cost)),
              std::string::npos);
  }
  EXPECT_NE(slurp(dir_ / "grounded" / "sas_plan").find("(grasp-o"), std::string::npos);
  EXPECT_NE(slurp(dir_ / "lifted" / "problem.pddl").find("; o6 = obj6\n"), std::string::npos);
}

TEST_F(PlanCli, ExternalPlannerCommandGivesTheSameCost) {
  const CommandRun internal = run("plan --json '" + scene_path("paper_fig1.json") + "'");
  const CommandRun external = run("plan --json --planner-cmd \"'" TABULA_BIN "' solve\" '" +
                                  scene_path("paper_fig1.json") + "'");
  ASSERT_EQ(external.exit_code, 0) << external.err;
  EXPECT_EQ(nlohmann::json::parse(external.out).at("plan").at("cost"),
            nlohmann::json::parse(internal.out).at("plan").at("cost"));
}

TEST_F(PlanCli, SvgIsWritten) {
  const CommandRun r = run("plan --svg top.svg '" + scene_path("paper_fig1.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = slurp(dir_ / "top.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("obj6"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST_F(PlanCli, GoalSubsetAndUnknownGoal) {
  const CommandRun r = run("plan --json --goal obj4 '" + scene_path("paper_fig1.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("goal"), nlohmann::json::array({"o4"}));
  const CommandRun bad = run("plan --goal nothing '" + scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(bad.exit_code, 30);
  EXPECT_NE(bad.err.find("--goal: no object \"nothing\""), std::string::npos) << bad.err;
}

TEST_F(PlanCli, BadSceneIsAOneLineErrorNamingTheField) {
  std::ofstream(dir_ / "bad.json") << R"({"format": "tabula-scene/1",
    "table": {"pose": {"xyz": [0.8, 0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 1.0]},
    "objects": [{"id": "a", "shape": "box", "size": [0.1, -1, 0.1],
                 "pose": {"xyz": [0.8, 0, 0.79], "rpy": [0, 0, 0]}}],
    "robot": {"model": "wam", "base": {"xyz": [0.06, 0, 1.071], "rpy": [0, 0, 0]}}})";
  const CommandRun r = run("plan bad.json");
  EXPECT_EQ(r.exit_code, 31);
  EXPECT_EQ(r.err, "tabula plan: bad.json: objects[0].size: expected 3 positive numbers\n");
  EXPECT_EQ(r.out, "");
}

TEST_F(PlanCli, GenerateIsDeterministicAndItsScenesPlan) {
  const CommandRun a = run("generate --objects 12 --seed 7");
  const CommandRun b = run("generate --objects 12 --seed 7 -o scene.json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(a.out, slurp(dir_ / "scene.json"));
  EXPECT_NE(a.out, run("generate --objects 12 --seed 8").out);
  // A random clutter may have no plan (three objects that block each other every way); the
  // exit code then says so, and the JSON is complete either way.
  const CommandRun plan = run("plan --json scene.json");
  const auto j = nlohmann::json::parse(plan.out);
  EXPECT_EQ(j.at("objects").size(), 12u);
  EXPECT_EQ(plan.exit_code, j.at("plan").at("status") == "solved" ? 0 : 11) << plan.err;
  const CommandRun fifty = run("generate --objects 50 --seed 3");
  EXPECT_EQ(fifty.exit_code, 0) << fifty.err;
}

TEST_F(PlanCli, EveryBundledOriginalWorldPlans) {
  for (const auto& entry : fs::directory_iterator(scene_path("original"))) {
    const CommandRun r = run("plan --json '" + entry.path().string() + "'");
    EXPECT_EQ(r.exit_code, 0) << entry.path() << ": " << r.err;
  }
}

}  // namespace
