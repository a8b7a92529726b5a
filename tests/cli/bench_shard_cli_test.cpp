// System tests of `bench clear --shard I/N`, `bench merge` and `bench clear --record DIR`:
// shards run side by side (xargs -P 2) and merged give the JSON of the single run (compared
// byte for byte with the time fields removed: decision_ms and wall_s, which differ from run to
// run; everything else, simulated time included, is deterministic); merging a whole run gives
// it back byte for byte, times included (every decision time travels in the JSON); parts that
// do not make one run are exit 31; a bad --shard is exit 30; --record writes one complete file
// per table of the shard; and a MuJoCo smoke run reports the physical figures.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/bench_json.hpp"
#include "support/cli_run.hpp"

namespace {

using tabula::test::CommandRun;
using ::testing::HasSubstr;

class BenchShardCli : public tabula::test::CliTest {
 protected:
  /// Runs a shell command in the scratch directory.
  CommandRun shell(const std::string& command) {
    return tabula::test::capture("cd '" + dir_.string() + "' && " + command);
  }
};

/// A budget no decision reaches even on a loaded machine (past it, plans depend on speed).
const std::string kBench =
    "bench clear --objects 3 --scenes 5 --seed 7 --budget-ms 60000 --json";

using tabula::test::without_times;  // support/bench_json.hpp

TEST_F(BenchShardCli, ShardsRunInParallelMergeIntoTheSingleRun) {
  const CommandRun single = run(kBench);
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const CommandRun shards = shell("printf '0\\n1\\n2\\n' | xargs -P 2 -I{} sh -c \"'" TABULA_BIN
                                  "' " + kBench + " --shard {}/3 > part{}.json\"; echo $?");
  ASSERT_EQ(shards.out, "0\n");
  const nlohmann::json part1 = nlohmann::json::parse(tabula::test::slurp(dir_ / "part1.json"));
  EXPECT_EQ(part1.at("shard"), (nlohmann::json{{"index", 1}, {"count", 3}, {"tables", 5}}));
  ASSERT_EQ(part1.at("runs").size(), 2u);  // tables 1 and 4
  EXPECT_EQ(part1.at("runs")[1].at("table"), 4);
  EXPECT_EQ(part1.at("runs")[1].at("seed"), 11);

  const CommandRun merged = run("bench merge part2.json part0.json part1.json");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  const nlohmann::json whole = nlohmann::json::parse(single.out);
  const nlohmann::json combined = nlohmann::json::parse(merged.out);
  EXPECT_EQ(without_times(combined).dump(1), without_times(whole).dump(1));
  EXPECT_FALSE(combined.contains("shard"));
  EXPECT_EQ(combined.at("decisions"), whole.at("decisions"));
}

TEST_F(BenchShardCli, MergingAWholeRunGivesItBackByteForByte) {
  const CommandRun single = run(kBench);
  ASSERT_EQ(single.exit_code, 0) << single.err;
  write("whole.json", single.out);
  const CommandRun merged = run("bench merge whole.json");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(merged.out, single.out);
}

TEST_F(BenchShardCli, PartsThatAreNotOneRunAreExit31) {
  const std::string shard = "bench clear --objects 2 --scenes 3 --seed 7 --no-ik --json --shard ";
  ASSERT_EQ(shell("'" TABULA_BIN "' " + shard + "0/2 > a.json && '" TABULA_BIN "' " + shard +
                  "1/2 > b.json && '" TABULA_BIN "' " + shard + "1/2 --budget-ms 100 > c.json && '" +
                  TABULA_BIN "' " + shard + "1/2 --pulls off > d.json")
                .exit_code,
            0);
  // A part claiming more shards than a run can have tables (it would size the merge's table).
  nlohmann::json huge = nlohmann::json::parse(tabula::test::slurp(dir_ / "b.json"));
  huge["shard"]["count"] = 1000000000000ULL;
  write("huge.json", huge.dump());
  struct Case {
    std::string parts;
    std::string message;
  };
  const Case cases[] = {
      {"a.json", "tabula bench merge: shards missing: 1 (of 0 to 1)\n"},
      {"a.json b.json a.json", "tabula bench merge: a.json: shard: 0/2 given twice\n"},
      {"a.json c.json", "tabula bench merge: c.json: options: not those of a.json\n"},
      {"a.json d.json", "tabula bench merge: d.json: options: not those of a.json\n"},
      {"a.json huge.json", "tabula bench merge: huge.json: shard: count 1000000000000 above 1000000\n"},
      {"a.json nothing.json", "tabula bench merge: nothing.json: cannot read\n"},
  };
  for (const Case& c : cases) {
    const CommandRun r = run("bench merge " + c.parts);
    EXPECT_EQ(r.exit_code, 31) << c.parts;
    EXPECT_EQ(r.err, c.message) << c.parts;
    EXPECT_EQ(r.out, "") << c.parts;
  }
  write("bad.json", "{\"format\": \"tabula-bench/1\", \"command\": \"clear\"");
  const CommandRun bad = run("bench merge bad.json");
  EXPECT_EQ(bad.exit_code, 31);
  EXPECT_THAT(bad.err, HasSubstr("bad.json: not JSON: "));
}

TEST_F(BenchShardCli, PerceivedShardsMergeWithTheirGroundTruth) {
  const std::string bench = "bench clear --perceive --objects 2 --scenes 2 --seed 7 --json";
  const CommandRun single = run(bench);
  ASSERT_EQ(single.exit_code, 0) << single.err;
  ASSERT_EQ(shell("'" TABULA_BIN "' " + bench + " --shard 0/2 > p0.json && '" TABULA_BIN "' " +
                  bench + " --shard 1/2 > p1.json")
                .exit_code,
            0);
  const CommandRun merged = run("bench merge p0.json p1.json");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  const nlohmann::json whole = nlohmann::json::parse(single.out);
  const nlohmann::json combined = nlohmann::json::parse(merged.out);
  EXPECT_EQ(whole.at("options").at("perceive"), true);
  EXPECT_EQ(whole.at("ground_truth").at("objects"), 4);
  EXPECT_EQ(without_times(combined).dump(1), without_times(whole).dump(1));
  // Perceived and ground-truth-only parts are not one run.
  ASSERT_EQ(shell("'" TABULA_BIN "' bench clear --objects 2 --scenes 2 --seed 7 --json "
                  "--shard 1/2 > t1.json")
                .exit_code,
            0);
  const CommandRun mixed = run("bench merge p0.json t1.json");
  EXPECT_EQ(mixed.exit_code, 31);
  EXPECT_EQ(mixed.err, "tabula bench merge: t1.json: options: not those of p0.json\n");
}

TEST_F(BenchShardCli, BadShardsAreExit30) {
  for (const std::string shard : {"3/3", "x", "1/0", "-1/2", "1/2/3"}) {
    const CommandRun r = run("bench clear --objects 2 --scenes 2 --shard " + shard);
    EXPECT_EQ(r.exit_code, 30) << shard;
    EXPECT_THAT(r.err, HasSubstr("--shard: '" + shard + "': ")) << shard;
    EXPECT_EQ(r.out, "") << shard;
  }
  EXPECT_THAT(run("bench clear --shard 3/3").err,
              HasSubstr("I must be in [0, 2] (0-based: shards 0/3 to 2/3)"));
}

TEST_F(BenchShardCli, RecordWritesEachTableOfTheShardWhole) {
  const CommandRun r =
      run("bench clear --objects 3 --scenes 4 --seed 7 --no-ik --shard 1/2 --record rec --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json bench = nlohmann::json::parse(r.out);
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir_ / "rec")) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"table-0001.json", "table-0003.json"}));
  for (const nlohmann::json& run : bench.at("runs")) {
    char name[32];
    std::snprintf(name, sizeof name, "table-%04d.json", run.at("table").get<int>());
    const nlohmann::json rec = nlohmann::json::parse(tabula::test::slurp(dir_ / "rec" / name));
    EXPECT_EQ(rec.at("format"), "tabula-record/1");
    EXPECT_EQ(rec.at("table"), run.at("table"));
    EXPECT_EQ(rec.at("seed"), run.at("seed"));
    EXPECT_EQ(rec.at("status"), run.at("status"));
    const nlohmann::json& steps = rec.at("steps");
    ASSERT_EQ(steps.size(), run.at("actions").get<std::size_t>() + 1);
    EXPECT_EQ(steps[0].at("objects").size(), 3u);
    EXPECT_EQ(steps.back().at("objects").size(), 3u - run.at("removed").get<std::size_t>());
    EXPECT_EQ(steps[0].at("objects")[0].at("position").size(), 3u);
    EXPECT_EQ(steps[0].at("objects")[0].at("quaternion").size(), 4u);
    EXPECT_FALSE(steps[1].at("action").get<std::string>().empty());
  }
}

TEST_F(BenchShardCli, RecordIntoAFileIsExit33) {
  write("file.txt", "x");
  const CommandRun r = run("bench clear --objects 2 --scenes 1 --no-ik --record file.txt/rec");
  EXPECT_EQ(r.exit_code, 33) << r.err;
  EXPECT_THAT(r.err, HasSubstr("tabula bench clear: --record: cannot make the directory "
                               "file.txt/rec"));
  EXPECT_EQ(r.out, "");
}

TEST_F(BenchShardCli, MujocoSmokeRunReportsPhysicalFigures) {
  const CommandRun r = run("bench clear --sim mujoco --objects 2 --scenes 2 --seed 101 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("tables_cleared"), 2);
  EXPECT_GT(j.at("simulated_s").get<double>(), 0);
  EXPECT_EQ(j.at("fell_off"), 0);
  EXPECT_EQ(j.at("pushes_losing"), 0);
  for (const nlohmann::json& run : j.at("runs")) {
    EXPECT_GT(run.at("simulated_s").get<double>(), 0);
    EXPECT_GT(run.at("wall_s").get<double>(), 0);
    EXPECT_EQ(run.at("decision_ms").at("all").size(), run.at("decisions").get<std::size_t>());
    for (const char* key : {"grasp_failures", "outcome_differed", "failed_actions"}) {
      EXPECT_TRUE(run.at(key).is_number_integer()) << key;
    }
  }
  const CommandRun text = run("bench clear --sim mujoco --objects 2 --scenes 1 --seed 101");
  EXPECT_THAT(text.out, HasSubstr("objects lost           0: 0 pushes of "));
  EXPECT_THAT(text.out, HasSubstr("grasp failures         0 of "));
  EXPECT_THAT(text.out, HasSubstr("outcome differed       "));
  EXPECT_THAT(text.out, HasSubstr("time per table         wall mean "));
}

}  // namespace
