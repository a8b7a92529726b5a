// Hardening of the command line itself (issue 11): option values checked at parse time, one
// mapping from exceptions to exit codes, unknown commands, unreadable inputs, JSON output of
// non-UTF-8 paths, stdout write errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <new>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include <cstdlib>

#include "errors.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"
#include "tabula/scene/scene_io.hpp"

namespace {

namespace fs = std::filesystem;
using tabula::test::CommandRun;

std::string scene_path(const std::string& name) {
  return "'" + tabula::test::bundled_scene_path(name) + "'";
}
std::string gripper_domain() { return "'" TABULA_TEST_DATA_DIR "/pddl/gripper/domain.pddl'"; }
std::string gripper_problem() { return "'" TABULA_TEST_DATA_DIR "/pddl/gripper/prob01.pddl'"; }

class HardeningCli : public tabula::test::CliTest {
 protected:
  /// Runs a command that must be refused as a bad command line, with `expected` in the message.
  void expect_usage_error(const std::string& args, const std::string& expected) {
    const CommandRun r = run(args);
    EXPECT_EQ(r.exit_code, tabula::cli::kUsageError) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
};

// Item 5: NaN passed CLI11's checks (NaN > 0 and NaN < 0 are both false) and then aborted.
TEST_F(HardeningCli, NanIsRefusedWhereANumberIsExpected) {
  expect_usage_error("clear " + scene_path("paper_fig1.json") + " --push-noise nan",
                     "--push-noise: expected a number in [0, 1], got 'nan'");
  expect_usage_error("solve " + gripper_domain() + " " + gripper_problem() + " --time-limit nan",
                     "--time-limit: expected a number in (0, 1e+06] s, got 'nan'");
  expect_usage_error("clear " + scene_path("paper_fig1.json") + " --budget-ms nan",
                     "--budget-ms: expected a number in (0, 1e+09] ms, got 'nan'");
  expect_usage_error("generate --stack-prob nan", "--stack-prob: expected a number in [0, 1]");
  expect_usage_error("generate --spread inf", "--spread: expected a number in (0, 10] m");
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));
}

// Item 13: ranges in readable numbers, and a positive number's range is open at 0.
TEST_F(HardeningCli, RangesAreReadable) {
  const CommandRun r = run("clear " + scene_path("paper_fig1.json") + " --budget-ms 0");
  EXPECT_EQ(r.exit_code, tabula::cli::kUsageError);
  EXPECT_NE(r.err.find("expected a number in (0, 1e+09] ms, got 0"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("179769"), std::string::npos) << r.err;  // DBL_MAX in full
  EXPECT_LT(r.err.size(), 200u) << r.err;
}

// The budget after a timed-out decision is a fraction of --budget-ms: in (0, 1].
TEST_F(HardeningCli, TheBudgetAfterATimeoutIsAFractionOfTheBudget) {
  for (const char* value : {"0", "1.5", "nan"}) {
    expect_usage_error("clear " + scene_path("paper_fig1.json") + " --budget-after-timeout " +
                           value,
                       "--budget-after-timeout: expected a number in (0, 1]");
  }
  const CommandRun r =
      run("clear " + scene_path("paper_fig1.json") + " --budget-after-timeout 1 --no-ik");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// Item 21: integers are decimal digits within their range; no silent wrap-around.
TEST_F(HardeningCli, IntegersAreDigitsWithinTheirRange) {
  expect_usage_error("clear " + scene_path("paper_fig1.json") + " --seed -1",
                     "--seed: expected an integer in [0, 18446744073709551615], got '-1'");
  expect_usage_error("clear " + scene_path("paper_fig1.json") + " --seed 1e23",
                     "got '1e23'");
  expect_usage_error("generate --seed 18446744073709551616", "--seed: expected an integer");
  expect_usage_error("clear " + scene_path("paper_fig1.json") + " --max-steps 0",
                     "--max-steps: expected an integer in [1, 1000000], got 0");
  expect_usage_error("generate --objects 0", "--objects: expected an integer in [1, 100000]");
  expect_usage_error("solve " + gripper_domain() + " " + gripper_problem() + " --weight 2.5",
                     "--weight: expected an integer in [1, 1000], got '2.5'");
  expect_usage_error("solve " + gripper_domain() + " " + gripper_problem() +
                         " --memory-limit 99999999999",
                     "--memory-limit: expected an integer in [1, 1048576]");
  // The largest seed is accepted and used.
  const CommandRun r = run("generate --objects 3 --seed 18446744073709551615");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("tabula-scene/1"), std::string::npos);
}

// Item 21: options that do nothing without another one are refused without it.
TEST_F(HardeningCli, OptionsThatNeedAnotherOne) {
  expect_usage_error("plan " + scene_path("paper_fig1.json") + " --grounded",
                     "--grounded requires --pddl-out");
  expect_usage_error("clear " + scene_path("paper_fig1.json") + " --seed 5",
                     "--seed requires --push-noise");
  const CommandRun r = run("clear " + scene_path("paper_fig1.json") + " --seed 5 --push-noise 0.05");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// Item 21: the positional plan file and --plan-file name the same thing: both is an error.
TEST_F(HardeningCli, PlanFileGivenTwiceIsRefused) {
  expect_usage_error("solve " + gripper_domain() + " " + gripper_problem() +
                         " first.plan --plan-file second.plan",
                     "solve: the plan file is given twice");
  EXPECT_FALSE(fs::exists(dir_ / "first.plan"));
  EXPECT_FALSE(fs::exists(dir_ / "second.plan"));
}

// Item 14: an unknown command is named as such.
TEST_F(HardeningCli, UnknownCommandIsNamed) {
  expect_usage_error("frobnicate", "unknown command 'frobnicate' (commands: clear, plan, generate, solve");
  expect_usage_error("", "A subcommand is required");
}

// Item 14: a directory or a missing file, in the operating system's words.
TEST_F(HardeningCli, UnreadableScenesSayWhy) {
  fs::create_directories(dir_ / "scenes");
  for (const char* command : {"plan", "clear"}) {
    CommandRun r = run(std::string(command) + " scenes");
    EXPECT_EQ(r.exit_code, tabula::cli::kInputError) << r.err;
    EXPECT_EQ(r.err, "tabula " + std::string(command) + ": scenes: cannot read: Is a directory\n");
    r = run(std::string(command) + " missing.json");
    EXPECT_EQ(r.exit_code, tabula::cli::kInputError) << r.err;
    EXPECT_EQ(r.err, "tabula " + std::string(command) + ": missing.json: cannot read: No such file or directory\n");
  }
}

// Item 21: `plan` refuses an unknown robot model as `clear` does.
TEST_F(HardeningCli, PlanRefusesAnUnknownRobot) {
  std::string text = tabula::test::slurp(tabula::test::bundled_scene_path("paper_fig1.json"));
  const std::size_t at = text.find("\"wam\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 5, "\"r2d2\"");
  write("r2d2.json", text);
  for (const char* command : {"plan", "clear"}) {
    const CommandRun r = run(std::string(command) + " r2d2.json");
    EXPECT_EQ(r.exit_code, tabula::cli::kInputError) << r.err;
    EXPECT_NE(r.err.find("r2d2.json: robot.model: unknown robot model 'r2d2'"), std::string::npos)
        << r.err;
  }
}

// Item 10, text output: an id with a line break is shown quoted, so one object stays one line.
TEST_F(HardeningCli, TextOutputShowsOddIdsOnOneLine) {
  std::string text = tabula::test::slurp(tabula::test::bundled_scene_path("paper_fig1.json"));
  const std::size_t at = text.find("\"obj0\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 6, R"("ob\nj0")");
  write("odd.json", text);
  for (const char* command : {"plan", "clear"}) {
    const CommandRun r = run(std::string(command) + " odd.json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(R"("ob\nj0")"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("\nj0"), std::string::npos) << "a line starts inside the id:\n" << r.out;
  }
}

// Every scene that loads can be planned: the dearest push the scene ranges allow (cost_gain ×
// safe_distance = 21) is within the planner's action costs, so plan does not exit 32.
TEST_F(HardeningCli, TheDearestPushALoadableSceneAllowsCanBePlanned) {
  std::string text = tabula::test::slurp(tabula::test::bundled_scene_path("paper_fig1.json"));
  const std::size_t end = text.rfind('}');
  ASSERT_NE(end, std::string::npos);
  text.insert(end, R"(, "planning": {"cost_gain": 420, "safe_distance": 0.05})");
  write("dear.json", text);
  const CommandRun r = run("plan --json dear.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  long dearest = 0;
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& object : j.at("objects")) {
    for (const auto& push : object.at("pushes")) {
      if (push.at("offered").get<bool>()) dearest = std::max(dearest, push.at("cost").get<long>());
    }
  }
  EXPECT_GT(dearest, 1000000) << "the test scene must have a close push";
  EXPECT_LE(dearest, 2147483647L);
}

// Item 6: a scene path that is not valid UTF-8 does not break --json.
TEST_F(HardeningCli, JsonOutputOfANonUtf8Path) {
  const std::string name = "scene-\xff\xfe.json";
  fs::copy_file(tabula::test::bundled_scene_path("paper_fig1.json"), dir_ / name);
  for (const char* command : {"plan", "clear"}) {
    const CommandRun r = run(std::string(command) + " --json '" + name + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("scene").get<std::string>(), "scene-\xEF\xBF\xBD\xEF\xBF\xBD.json");
  }
}

// Item 12: stdout that cannot be written is exit 33, for every command that prints.
TEST_F(HardeningCli, StdoutWriteErrorsAreReported) {
  for (const std::string& args : std::vector<std::string>{
           "generate --objects 5 > /dev/full", "plan --json " + scene_path("paper_fig1.json") + " > /dev/full",
        "clear --json " + scene_path("paper_fig1.json") + " > /dev/full",
        "solve --plan-file '' " + gripper_domain() + " " + gripper_problem() + " > /dev/full"}) {
    const CommandRun r = run(args);
    EXPECT_EQ(r.exit_code, tabula::cli::kOutputError) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("stdout: cannot write"), std::string::npos) << args << "\n" << r.err;
  }
}

// An output that names the file stdout is redirected to is written through stdout, after what
// was printed before, and nothing is lost (replacing the file would cut the shell off it).
TEST_F(HardeningCli, AnOutputOnRedirectedStdoutKeepsEverything) {
  const CommandRun r = run("plan " + scene_path("paper_fig1.json") + " --svg /dev/stdout > out.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string out = tabula::test::slurp(dir_ / "out.txt");
  EXPECT_NE(out.find("<svg"), std::string::npos);
  EXPECT_NE(out.find("plan: 9 steps"), std::string::npos) << out;
  const CommandRun appended =
      run("generate --objects 2 -o /dev/stdout >> out.txt && echo after >> out.txt");
  ASSERT_EQ(appended.exit_code, 0) << appended.err;
  const std::string all = tabula::test::slurp(dir_ / "out.txt");
  EXPECT_EQ(all.rfind(out, 0), 0u) << "what was there before is kept";
  EXPECT_NE(all.find("tabula-scene/1"), std::string::npos);
  EXPECT_EQ(all.substr(all.size() - 6), "after\n");
}

// Two outputs of one command naming one file: refused, nothing written.
TEST_F(HardeningCli, TwoOutputsNamingOneFileAreRefused) {
  const CommandRun r = run("plan " + scene_path("paper_fig1.json") + " --pddl-out q --svg q/problem.pddl");
  EXPECT_EQ(r.exit_code, tabula::cli::kOutputError) << r.err;
  EXPECT_NE(r.err.find("q/problem.pddl: cannot write: named by two outputs of this command"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "q"));
}

// An output inside a new output directory is written with it.
TEST_F(HardeningCli, AnSvgInsideANewPddlOutDirectory) {
  const CommandRun r = run("plan " + scene_path("paper_fig1.json") + " --pddl-out new --svg new/scene.svg");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"domain.pddl", "problem.pddl", "sas_plan", "scene.svg"}) {
    EXPECT_TRUE(fs::is_regular_file(dir_ / "new" / name)) << name;
  }
}

// The bundled files a command reads are inputs too.
TEST_F(HardeningCli, TheBundledDomainAndRobotAreNotOverwritten) {
  const fs::path data = fs::path(TABULA_TEST_DATA_DIR) / ".." / ".." / "data";
  fs::copy(data, dir_ / "data", fs::copy_options::recursive);
  const std::string domain_before = tabula::test::slurp(dir_ / "data/pddl/table-clearing.pddl");
  ::setenv("TABULA_DATA_DIR", (dir_ / "data").c_str(), 1);  // the commands read this copy
  for (const char* output : {"data/pddl/table-clearing.pddl", "data/robots/wam.urdf"}) {
    const CommandRun r = run("plan " + scene_path("paper_fig1.json") + " --svg " + output);
    EXPECT_EQ(r.exit_code, tabula::cli::kOutputError) << output << "\n" << r.err;
    EXPECT_NE(r.err.find("refusing to overwrite the input"), std::string::npos) << r.err;
  }
  ::unsetenv("TABULA_DATA_DIR");
  EXPECT_EQ(tabula::test::slurp(dir_ / "data/pddl/table-clearing.pddl"), domain_before);
}

// Help and version go to stdout too: a write error there is 33.
TEST_F(HardeningCli, HelpOnAFullDiskIsAnOutputError) {
  for (const char* args : {"--help > /dev/full", "solve --help > /dev/full", "--version > /dev/full"}) {
    const CommandRun r = run(args);
    EXPECT_EQ(r.exit_code, tabula::cli::kOutputError) << args << "\n" << r.err;
  }
}

// The one mapping of exceptions to exit codes.
TEST(ReportException, MapsEachKindToItsExitCode) {
  const auto code_of = [](auto error) {
    return tabula::cli::report_exception("test", std::make_exception_ptr(error));
  };
  EXPECT_EQ(code_of(tabula::scene::SceneError("s.json: objects[0]: off the table")),
            tabula::cli::kInputError);
  EXPECT_EQ(code_of(std::bad_alloc()), tabula::cli::kOutOfMemory);
  EXPECT_EQ(code_of(std::length_error("vector")), tabula::cli::kOutOfMemory);
  EXPECT_EQ(code_of(std::invalid_argument("a bug")), tabula::cli::kInternalError);
  EXPECT_EQ(code_of(std::runtime_error("a bug")), tabula::cli::kInternalError);
  EXPECT_EQ(code_of(42), tabula::cli::kInternalError);
}

TEST(OneLine, EscapesControlCharacters) {
  EXPECT_EQ(tabula::cli::one_line("a\nb\tc\x01"), "a\\nb\\tc\\x01");
  EXPECT_EQ(tabula::cli::one_line("caf\xc3\xa9"), "caf\xc3\xa9");  // UTF-8 kept
}

TEST(OptionChecks, FiniteAndIntegerValues) {
  auto positive = tabula::cli::finite_positive(10, "m");
  std::string value = "0.5";
  EXPECT_EQ(positive(value), "");
  for (const char* bad : {"0", "-1", "nan", "inf", "1e999", "11", "", "1x"}) {
    value = bad;
    EXPECT_NE(positive(value), "") << bad;
  }
  auto integer = tabula::cli::integer_in(1, 5);
  for (const char* good : {"1", "5", "+3", "0005"}) {
    value = good;
    EXPECT_EQ(integer(value), "") << good;
  }
  for (const char* bad : {"0", "6", "-1", "1e0", "0x3", "3.0", "", " 3"}) {
    value = bad;
    EXPECT_NE(integer(value), "") << bad;
  }
  EXPECT_EQ(tabula::cli::readable(1.7976931348623157e308), "1.79769e+308");
}

}  // namespace
