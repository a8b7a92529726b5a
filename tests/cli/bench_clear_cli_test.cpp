// System tests of `tabula bench clear`: the JSON totals and runs, --jobs giving the results of
// one job, CSV rows, scene files instead of generated tables, bad command lines, and the
// progress bar (only on a terminal).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "progress.hpp"
#include "support/bundled_scenes.hpp"
#include "support/bench_json.hpp"
#include "support/cli_run.hpp"

namespace {

using tabula::test::CommandRun;

class BenchClearCli : public tabula::test::CliTest {};

using tabula::test::without_times;  // support/bench_json.hpp

TEST_F(BenchClearCli, JsonHasTheTotalsOfItsRuns) {
  const CommandRun r = run("bench clear --objects 5 --scenes 3 --seed 101 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("format"), "tabula-bench/1");
  EXPECT_EQ(j.at("tables"), 3);
  EXPECT_EQ(j.at("objects"), 15);
  ASSERT_EQ(j.at("runs").size(), 3u);
  int removed = 0, cleared = 0, left = 0, actions = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& run = j.at("runs")[i];
    EXPECT_EQ(run.at("table"), i);
    EXPECT_EQ(run.at("seed"), 101 + i);
    EXPECT_EQ(run.at("objects"), 5);
    EXPECT_EQ(run.at("removed").get<int>() + static_cast<int>(run.at("left").size()), 5);
    EXPECT_EQ(run.at("actions"), run.at("pushes").get<int>() + run.at("grasps").get<int>());
    const std::set<std::string> statuses = {"cleared", "partially cleared", "no progress",
                                            "step limit", "planning failed"};
    EXPECT_EQ(statuses.count(run.at("status").get<std::string>()), 1u) << run.at("status");
    EXPECT_TRUE(run.at("decision_ms").contains("p95"));
    EXPECT_TRUE(run.at("ik_checks").contains("lazy"));
    removed += run.at("removed").get<int>();
    cleared += run.at("status") == "cleared" ? 1 : 0;
    left += static_cast<int>(run.at("left").size());
    actions += run.at("actions").get<int>();
  }
  EXPECT_EQ(j.at("objects_removed"), removed);
  EXPECT_EQ(j.at("tables_cleared"), cleared);
  EXPECT_EQ(j.at("actions"), actions);
  int by_reason = 0;
  for (const auto& [reason, count] : j.at("objects_left_by_reason").items()) {
    by_reason += count.get<int>();
  }
  EXPECT_EQ(by_reason, left);
  const auto& ms = j.at("decision_ms");
  EXPECT_GT(ms.at("max").get<double>(), 0);
  EXPECT_LE(ms.at("p95").get<double>(), ms.at("max").get<double>());
  EXPECT_LE(ms.at("mean").get<double>(), ms.at("max").get<double>());
  // stderr is a file here, not a terminal: no progress bar.
  EXPECT_EQ(r.err, "");
}

TEST_F(BenchClearCli, TwoJobsPrintWhatOneJobPrints) {
  // A budget no decision reaches, even on a loaded machine: past it, plans depend on speed.
  const std::string args =
      "bench clear --objects 5 --scenes 4 --seed 11 --push-noise 0.05 --budget-ms 60000 --json";
  const CommandRun one = run(args + " --jobs 1");
  const CommandRun two = run(args + " --jobs 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(without_times(nlohmann::json::parse(two.out)).dump(1),
            without_times(nlohmann::json::parse(one.out)).dump(1));
}

TEST_F(BenchClearCli, CsvHasAHeaderAndOneRowPerTable) {
  const CommandRun r = run("bench clear --objects 5 --scenes 4 --seed 101 --csv --jobs 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line.rfind("table,seed,file,objects,removed,actions,status,", 0), 0u) << line;
  int rows = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(line.rfind(std::to_string(rows) + "," + std::to_string(101 + rows) + ",,5,", 0),
              0u)
        << line;
    ++rows;
  }
  EXPECT_EQ(rows, 4);
}

TEST_F(BenchClearCli, TableForPeopleNamesEveryFigure) {
  const CommandRun r = run("bench clear --objects 5 --scenes 3 --seed 101 --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* figure : {"tables fully cleared", "objects removed", "objects left",
                             "per object removed", "pushes", "grasps", "replans",
                             "IK checks", "lazy ", "eager ", "decision time", "p95",
                             "wall time", "(2 jobs)"}) {
    EXPECT_NE(r.out.find(figure), std::string::npos) << figure << "\n" << r.out;
  }
}

TEST_F(BenchClearCli, SceneFilesInsteadOfGeneratedTables) {
  const std::string demo = tabula::test::bundled_scene_path("paper_fig1.json");
  const std::string far = tabula::test::bundled_scene_path("beyond_reach.json");
  const CommandRun r = run("bench clear --json '" + demo + "' '" + far + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;  // the bench ran, whatever the tables' outcomes
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("runs").size(), 2u);
  EXPECT_EQ(j.at("runs")[0].at("file"), demo);
  EXPECT_FALSE(j.at("runs")[0].contains("seed"));
  EXPECT_EQ(j.at("runs")[0].at("status"), "cleared");
  EXPECT_EQ(j.at("runs")[0].at("removed"), 7);
  EXPECT_EQ(j.at("runs")[1].at("file"), far);
  EXPECT_NE(j.at("runs")[1].at("status"), "cleared");
  EXPECT_FALSE(j.at("runs")[1].at("left").empty());
  EXPECT_FALSE(j.at("runs")[1].at("left")[0].at("reason").get<std::string>().empty());
  EXPECT_EQ(j.at("tables_cleared"), 1);
  EXPECT_FALSE(j.at("objects_left_by_reason").empty());
}

TEST_F(BenchClearCli, BadCommandLinesExitThirtyWithOneLine) {
  const std::string demo = tabula::test::bundled_scene_path("paper_fig1.json");
  const struct {
    std::string args;
    std::string message;
  } cases[] = {
      {"bench clear --objects 0", "--objects"},
      {"bench clear --scenes 1e3", "--scenes"},
      {"bench clear --jobs -1", "--jobs"},
      {"bench clear --push-noise nan", "--push-noise"},
      {"bench clear --sim teleport", "--sim"},
      {"bench clear --json --csv", "excludes"},
      {"bench clear --objects 5 '" + demo + "'", "not with scene files"},
      {"bench", "subcommand"},
      {"bench clear --objects 1000 --scenes 2", "--objects 1000, seed 1: "},
  };
  for (const auto& c : cases) {
    const CommandRun r = run(c.args);
    EXPECT_EQ(r.exit_code, 30) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << c.args << ": one line\n" << r.err;
    EXPECT_EQ(r.out, "") << c.args;
  }
}

TEST_F(BenchClearCli, BadSceneFileExitsThirtyOne) {
  const std::string bad = write("bad.json", "{\"format\": \"tabula-scene/1\", \"objects\": 3}");
  const CommandRun r = run("bench clear '" + bad + "'");
  EXPECT_EQ(r.exit_code, 31) << r.err;
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_EQ(r.out, "");
  const CommandRun missing = run("bench clear no-such-file.json");
  EXPECT_EQ(missing.exit_code, 31) << missing.err;
  EXPECT_NE(missing.err.find("no-such-file.json"), std::string::npos) << missing.err;
}

TEST_F(BenchClearCli, HelpExplainsTheOptionsAndExitCodes) {
  const CommandRun r = run("bench clear --help");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* word : {"--objects", "--scenes", "--seed", "--jobs", "--json", "--csv",
                           "--sim", "--push-noise", "--budget-ms", "--no-ik", "--max-steps",
                           "tabula-bench/1", "nearest rank", "Exit codes"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  }
  const CommandRun top = run("--help");
  EXPECT_NE(top.out.find("bench"), std::string::npos);
}

TEST_F(BenchClearCli, ProgressBarOnATerminal) {
  // script(1) (util-linux, essential on Debian) runs the command on a pseudo-terminal; stdout
  // goes to a file, so what script records is stderr: the progress bar.
  if (tabula::test::capture("command -v script >/dev/null").exit_code != 0) {
    GTEST_SKIP() << "script(1) not installed";
  }
  const std::string out = (dir_ / "out.json").string();
  const tabula::test::CommandRun r = tabula::test::capture(
      "script -qec \"'" TABULA_BIN "' bench clear --objects 5 --scenes 3 --json >'" + out +
      "'\" /dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("\rbench clear ["), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3/3 100 %"), std::string::npos) << r.out;
  EXPECT_EQ(nlohmann::json::parse(tabula::test::slurp(out)).at("tables"), 3);
}

TEST(ProgressBar, RedrawsOneLineAndEndsItWithANewline) {
  std::ostringstream out;
  {
    tabula::cli::ProgressBar bar(out, 3, "bench clear", true, std::chrono::milliseconds(0));
    bar.update(0);
    bar.update(1);
    bar.update(3);
  }
  const std::string text = out.str();
  EXPECT_EQ(text.front(), '\r');
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 3);
  EXPECT_NE(text.find("bench clear ["), std::string::npos) << text;
  EXPECT_NE(text.find("3/3 100 %"), std::string::npos) << text;
}

TEST(ProgressBar, EstimatesTheTimeLeftFromTheRateSoFar) {
  std::ostringstream out;
  const tabula::cli::ProgressBar bar(out, 4, "", true);
  EXPECT_NE(bar.line(1, 2.0).find("1/4  25 %  ~6.0 s left"), std::string::npos) << bar.line(1, 2);
  EXPECT_EQ(bar.line(0, 2.0).find("left"), std::string::npos);  // no estimate before one is done
  EXPECT_NE(bar.line(3, 150).find("~50 s left"), std::string::npos) << bar.line(3, 150);
  EXPECT_NE(bar.line(1, 100).find("~5 min 00 s left"), std::string::npos) << bar.line(1, 100);
}

TEST(ProgressBar, DisabledWritesNothing) {
  std::ostringstream out;
  {
    tabula::cli::ProgressBar bar(out, 2, "x", false);
    bar.update(1);
    bar.update(2);
  }
  EXPECT_EQ(out.str(), "");
}

}  // namespace
