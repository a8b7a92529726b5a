// System tests of issue 11's output items: every file tabula writes (items 1, 2, 11, 12, 20).
// The command, its exit code, its message, and the file system afterwards: inputs byte-equal,
// special files still special, no partial, stale or temporary files. Devices are reached through
// symlinks in the scratch directory, so that a regression replaces a link, never a real device.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"
#include "support/pddl_files.hpp"

namespace {

namespace fs = std::filesystem;

using tabula::test::CommandRun;
using tabula::test::slurp;

std::string tc(const std::string& rel) {
  return tabula::test::data_path("pddl/table-clearing/" + rel);
}
std::string scene_path(const std::string& name) { return tabula::test::bundled_scene_path(name); }

const char* const kUnsolvableDomain = R"((define (domain u) (:predicates (a) (b))
  (:action make-a :parameters () :precondition (b) :effect (a))))";
const char* const kUnsolvableProblem = "(define (problem p) (:domain u) (:init) (:goal (a)))";

/// An external planner that says "unsolvable" as Fast Downward does (exit 11, no plan file).
const char* const kUnsolvablePlanner = "--planner-cmd \"sh -c 'exit 11' --\"";

class HardeningOutputCli : public tabula::test::CliTest {
 protected:
  /// The names in the scratch directory (or a directory in it), stderr.txt left out.
  std::set<std::string> listing(const fs::path& sub = {}) const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_ / sub)) {
      const std::string name = entry.path().filename().string();
      if (name != "stderr.txt") names.insert(name);
    }
    return names;
  }
  /// Copies of the bundled lifted table-clearing domain and a problem into the scratch directory.
  void copy_pddl() {
    fs::copy_file(tc("lifted/domain.pddl"), dir_ / "domain.pddl");
    fs::copy_file(tc("lifted/n7-s1.pddl"), dir_ / "problem.pddl");
  }
  void copy_scene(const std::string& name, const fs::path& to) {
    fs::copy_file(scene_path(name), dir_ / to);
  }
};

// ---- Item 1: symlinks, FIFOs, devices and a user's FILE.tmp ----

TEST_F(HardeningOutputCli, PlanFileThroughASymlinkWritesItsTargetAndKeepsTheLink) {
  copy_pddl();
  fs::create_directories(dir_ / "plans");
  fs::create_symlink("plans/latest", dir_ / "link");
  const CommandRun r = run("solve domain.pddl problem.pddl --plan-file link");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link"));
  EXPECT_EQ(slurp(dir_ / "plans" / "latest"), r.out);
  EXPECT_EQ(listing("plans"), std::set<std::string>{"latest"});  // no temporary file left
}

TEST_F(HardeningOutputCli, PlanFileFifoIsWrittenDirectlyAndStaysAFifo) {
  copy_pddl();
  ASSERT_EQ(::mkfifo((dir_ / "pipe").c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = slurp(dir_ / "pipe"); });
  const CommandRun r = run("solve domain.pddl problem.pddl --plan-file pipe");
  reader.join();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(received, r.out);
  EXPECT_NE(received.find("; cost = 7"), std::string::npos) << received;
  EXPECT_TRUE(fs::is_fifo(dir_ / "pipe"));
}

TEST_F(HardeningOutputCli, PlanFileDevNullIsWrittenAndStaysADevice) {
  copy_pddl();
  fs::create_symlink("/dev/null", dir_ / "null");
  const CommandRun r = run("solve domain.pddl problem.pddl --plan-file null");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "null"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(listing(), (std::set<std::string>{"domain.pddl", "null", "problem.pddl"}));
}

TEST_F(HardeningOutputCli, PlanFileDevStdoutIntoAPipeIsWrittenDirectly) {
  copy_pddl();
  const CommandRun r = run("solve domain.pddl problem.pddl --plan-file /dev/stdout");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string plan = r.out.substr(0, r.out.size() / 2);
  EXPECT_EQ(r.out, plan + plan);  // the plan file, then the plan printed
  EXPECT_NE(plan.find("; cost = 7"), std::string::npos) << r.out;
  EXPECT_EQ(listing(), (std::set<std::string>{"domain.pddl", "problem.pddl"}));
}

TEST_F(HardeningOutputCli, PlanFileDevFullIsExit33WithTheOsReason) {
  copy_pddl();
  fs::create_symlink("/dev/full", dir_ / "full");
  const CommandRun r = run("solve domain.pddl problem.pddl --plan-file full");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_NE(r.err.find("tabula solve: full: cannot write: No space left on device\n"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "full"));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST_F(HardeningOutputCli, AUsersTmpFileIsNeverTouched) {
  copy_pddl();
  write("sas_plan.tmp", "my notes\n");
  const CommandRun r = run("solve domain.pddl problem.pddl");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "sas_plan.tmp"), "my notes\n");
  EXPECT_EQ(slurp(dir_ / "sas_plan"), r.out);
  EXPECT_EQ(listing(),
            (std::set<std::string>{"domain.pddl", "problem.pddl", "sas_plan", "sas_plan.tmp"}));
}

TEST_F(HardeningOutputCli, GenerateKeepsAnExistingFilesPermissions) {
  write("scene.json", "old\n");
  fs::permissions(dir_ / "scene.json", fs::perms(0640));
  const CommandRun r = run("generate --objects 3 -o scene.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(dir_ / "scene.json").find("tabula-scene/1"), std::string::npos);
  EXPECT_EQ(fs::status(dir_ / "scene.json").permissions(), fs::perms(0640));
  EXPECT_EQ(listing(), std::set<std::string>{"scene.json"});
}

// ---- Item 2: an output that is an input is refused (33), the input unchanged ----

TEST_F(HardeningOutputCli, SolveRefusesThePlanFileBeingTheProblem) {
  copy_pddl();
  const std::string before = slurp(dir_ / "problem.pddl");
  const CommandRun r = run("solve domain.pddl problem.pddl problem.pddl");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_EQ(r.err, "tabula solve: problem.pddl: refusing to overwrite the input problem.pddl\n");
  EXPECT_EQ(slurp(dir_ / "problem.pddl"), before);
  EXPECT_EQ(listing(), (std::set<std::string>{"domain.pddl", "problem.pddl"}));
}

TEST_F(HardeningOutputCli, SolveRefusesThePlanFileBeingTheDomainAlsoThroughASymlink) {
  copy_pddl();
  const std::string before = slurp(dir_ / "domain.pddl");
  CommandRun r = run("solve domain.pddl problem.pddl --plan-file domain.pddl");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_EQ(r.err, "tabula solve: domain.pddl: refusing to overwrite the input domain.pddl\n");
  fs::create_symlink("domain.pddl", dir_ / "alias");
  r = run("solve domain.pddl problem.pddl --plan-file alias");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_EQ(r.err, "tabula solve: alias: refusing to overwrite the input domain.pddl\n");
  EXPECT_EQ(slurp(dir_ / "domain.pddl"), before);
  EXPECT_TRUE(fs::is_symlink(dir_ / "alias"));
}

TEST_F(HardeningOutputCli, PlanRefusesTheSvgBeingTheScene) {
  copy_scene("paper_fig1.json", "scene.json");
  const std::string before = slurp(dir_ / "scene.json");
  const CommandRun r = run("plan scene.json --svg scene.json");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_EQ(r.err, "tabula plan: scene.json: refusing to overwrite the input scene.json\n");
  EXPECT_EQ(slurp(dir_ / "scene.json"), before);
  EXPECT_EQ(listing(), std::set<std::string>{"scene.json"});
}

TEST_F(HardeningOutputCli, PlanRefusesPddlOutOverTheSceneAndWritesNothing) {
  fs::create_directories(dir_ / "d");
  copy_scene("paper_fig1.json", "d/problem.pddl");
  const std::string before = slurp(dir_ / "d" / "problem.pddl");
  const CommandRun r = run("plan d/problem.pddl --pddl-out d");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_EQ(r.err, "tabula plan: d/problem.pddl: refusing to overwrite the input d/problem.pddl\n");
  EXPECT_EQ(slurp(dir_ / "d" / "problem.pddl"), before);
  EXPECT_EQ(listing("d"), std::set<std::string>{"problem.pddl"});  // no domain.pddl, no sas_plan
}

// ---- Item 11: all or none, nothing stale ----

TEST_F(HardeningOutputCli, PddlOutIsNotWrittenWhenTheSvgFails) {
  copy_scene("paper_fig1.json", "scene.json");
  fs::create_symlink("/dev/full", dir_ / "full.svg");
  CommandRun r = run("plan scene.json --pddl-out out --svg full.svg");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_EQ(r.err, "tabula plan: full.svg: cannot write: No space left on device\n");
  EXPECT_EQ(listing(), (std::set<std::string>{"full.svg", "scene.json"}));
  r = run("plan scene.json --pddl-out out --svg no/such/dir/x.svg");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_EQ(r.err, "tabula plan: no/such/dir/x.svg: cannot write: No such file or directory\n");
  EXPECT_EQ(listing(), (std::set<std::string>{"full.svg", "scene.json"}));
}

TEST_F(HardeningOutputCli, PddlOutRemovesAStaleSasPlanAndKeepsForeignFiles) {
  copy_scene("paper_fig1.json", "scene.json");
  fs::create_directories(dir_ / "out");
  write("out/sas_plan", "(grasp o0)\n; cost = 1 (general cost)\n");
  write("out/domain.pddl", "old\n");
  write("out/notes.txt", "mine\n");
  const CommandRun r = run(std::string("plan scene.json --pddl-out out ") + kUnsolvablePlanner);
  EXPECT_EQ(r.exit_code, 11) << r.err;
  EXPECT_NE(r.out.find("no plan: unsolvable"), std::string::npos) << r.out;
  EXPECT_EQ(listing("out"), (std::set<std::string>{"domain.pddl", "notes.txt", "problem.pddl"}));
  EXPECT_NE(slurp(dir_ / "out" / "domain.pddl").find("(define (domain"), std::string::npos);
  EXPECT_EQ(slurp(dir_ / "out" / "notes.txt"), "mine\n");
}

TEST_F(HardeningOutputCli, PddlOutWithATrailingSlashIsANewDirectoryAppearingWhole) {
  copy_scene("paper_fig1.json", "scene.json");
  const CommandRun r = run("plan scene.json --pddl-out new/out/");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(listing(), (std::set<std::string>{"new", "scene.json"}));
  EXPECT_EQ(listing("new"), std::set<std::string>{"out"});
  EXPECT_EQ(listing("new/out"), (std::set<std::string>{"domain.pddl", "problem.pddl", "sas_plan"}));
}

TEST_F(HardeningOutputCli, SolveWithoutAPlanRemovesTheOldPlanFile) {
  write("d.pddl", kUnsolvableDomain);
  write("p.pddl", kUnsolvableProblem);
  write("sas_plan", "(make-a)\n; cost = 1 (unit cost)\n");
  CommandRun r = run("solve d.pddl p.pddl");
  EXPECT_EQ(r.exit_code, 11) << r.err;
  EXPECT_NE(r.err.find("tabula solve: removed the old plan file sas_plan\n"), std::string::npos)
      << r.err;
  EXPECT_EQ(listing(), (std::set<std::string>{"d.pddl", "p.pddl"}));
  // Bad input (31): the same.
  write("sas_plan", "(make-a)\n");
  write("broken.pddl", "(define (problem p) (:domain u) (:init) (:goal (a))");
  r = run("solve d.pddl broken.pddl");
  EXPECT_EQ(r.exit_code, 31) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));
}

TEST_F(HardeningOutputCli, SolveWithoutAPlanLeavesSpecialFilesAndSymlinksAlone) {
  write("d.pddl", kUnsolvableDomain);
  write("p.pddl", kUnsolvableProblem);
  write("kept", "(make-a)\n");
  fs::create_symlink("kept", dir_ / "link");
  fs::create_symlink("/dev/null", dir_ / "null");
  CommandRun r = run("solve d.pddl p.pddl --plan-file link");
  EXPECT_EQ(r.exit_code, 11) << r.err;
  r = run("solve d.pddl p.pddl --plan-file null");
  EXPECT_EQ(r.exit_code, 11) << r.err;
  EXPECT_EQ(r.err.find("removed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link"));
  EXPECT_EQ(slurp(dir_ / "kept"), "(make-a)\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / "null"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(HardeningOutputCli, ReportIntoAnExistingDirectoryHoldsExactlyThisRun) {
  fs::create_directories(dir_ / "rep");
  for (int i = 1; i <= 9; ++i)
    write("rep/step-00" + std::to_string(i) + ".svg", "<svg>old</svg>\n");
  write("rep/step-1234.svg", "<svg>old</svg>\n");
  write("rep/clear.json", "{}\n");
  write("rep/notes.txt", "mine\n");
  write("rep/step-old.svg", "not a report name\n");
  const CommandRun r = run("clear --report rep '" + scene_path("reach_replan.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(listing("rep"),
            (std::set<std::string>{"clear.json", "notes.txt", "step-001.svg", "step-002.svg",
                                   "step-003.svg", "step-old.svg"}));
  EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "rep" / "clear.json")).at("steps").size(), 3u);
  EXPECT_NE(slurp(dir_ / "rep" / "step-001.svg"), "<svg>old</svg>\n");
  EXPECT_EQ(slurp(dir_ / "rep" / "notes.txt"), "mine\n");
}

TEST_F(HardeningOutputCli, ReportWithATrailingSlash) {
  const CommandRun r = run("clear --report rep/ '" + scene_path("reach_replan.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(listing(), std::set<std::string>{"rep"});
  EXPECT_EQ(listing("rep"),
            (std::set<std::string>{"clear.json", "step-001.svg", "step-002.svg", "step-003.svg"}));
}

TEST_F(HardeningOutputCli, ReportRefusesTheSceneInsideAndWritesNothing) {
  fs::create_directories(dir_ / "rep");
  copy_scene("reach_replan.json", "rep/clear.json");
  const std::string before = slurp(dir_ / "rep" / "clear.json");
  const CommandRun r = run("clear --report rep rep/clear.json");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_NE(
      r.err.find("tabula clear: rep/clear.json: refusing to overwrite the input rep/clear.json\n"),
      std::string::npos)
      << r.err;
  EXPECT_EQ(listing("rep"), std::set<std::string>{"clear.json"});
  EXPECT_EQ(slurp(dir_ / "rep" / "clear.json"), before);
}

// ---- Item 12: stdout's write errors are exit 33 ----

TEST_F(HardeningOutputCli, GenerateToAFullStdoutIsExit33) {
  const CommandRun r = run("generate > /dev/full");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_EQ(r.err, "tabula generate: stdout: cannot write: No space left on device\n");
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST_F(HardeningOutputCli, AClosedStdoutIsExit33) {
  const CommandRun r = run("generate >&-");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_EQ(r.err, "tabula generate: stdout: cannot write: Bad file descriptor\n");
}

TEST_F(HardeningOutputCli, PlanSolveAndClearToAFullStdoutAreExit33) {
  copy_pddl();
  CommandRun r = run("plan --json '" + scene_path("paper_fig1.json") + "' > /dev/full");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_EQ(r.err, "tabula plan: stdout: cannot write: No space left on device\n");
  r = run("solve domain.pddl problem.pddl --plan-file '' > /dev/full");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_NE(r.err.find("tabula solve: stdout: cannot write: No space left on device\n"),
            std::string::npos)
      << r.err;
  r = run("solve --json domain.pddl problem.pddl --plan-file '' > /dev/full");
  EXPECT_EQ(r.exit_code, 33);
  r = run("clear --json --no-ik '" + scene_path("reach_replan.json") + "' > /dev/full");
  EXPECT_EQ(r.exit_code, 33);
  EXPECT_NE(r.err.find("tabula clear: stdout: cannot write: No space left on device\n"),
            std::string::npos)
      << r.err;
  // An error of the command itself is kept: unsolvable stays 11 only when stdout worked.
  write("d.pddl", kUnsolvableDomain);
  write("p.pddl", kUnsolvableProblem);
  r = run("solve d.pddl p.pddl --plan-file '' > /dev/full");
  EXPECT_EQ(r.exit_code, 11) << r.err;  // nothing was printed on stdout: nothing was lost
}

// ---- Item 20: the external planner failing is exit 36; its files never stay ----

class HardeningExternalPlanner : public HardeningOutputCli {
 protected:
  void SetUp() override {
    HardeningOutputCli::SetUp();
    fs::create_directories(dir_ / "tmp");
    const char* old = std::getenv("TMPDIR");
    old_tmpdir_ = old != nullptr ? std::optional<std::string>(old) : std::nullopt;
    ::setenv("TMPDIR", (dir_ / "tmp").c_str(), 1);
  }
  void TearDown() override {
    if (old_tmpdir_) {
      ::setenv("TMPDIR", old_tmpdir_->c_str(), 1);
    } else {
      ::unsetenv("TMPDIR");
    }
    HardeningOutputCli::TearDown();
  }
  std::optional<std::string> old_tmpdir_;
};

TEST_F(HardeningExternalPlanner, AFailingPlannerIsExit36AndLeavesNoFiles) {
  const CommandRun r =
      run("plan --planner-cmd false --pddl-out out '" + scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 36);
  EXPECT_EQ(r.err, "tabula plan: external planner 'false' failed (exit 1)\n");
  EXPECT_EQ(listing(), std::set<std::string>{"tmp"});  // no --pddl-out either
  EXPECT_EQ(listing("tmp"), std::set<std::string>{});
}

TEST_F(HardeningExternalPlanner, APlannerKilledOrSilentIsExit36WithItsLastLine) {
  CommandRun r = run("plan --planner-cmd \"sh -c 'echo out of ideas; exit 5' --\" '" +
                     scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 36);
  EXPECT_EQ(r.err,
            "tabula plan: external planner 'sh -c 'echo out of ideas; exit 5' --' failed (exit 5): "
            "out of ideas\n");
  r = run("plan --planner-cmd \"sh -c 'kill -9 \\$\\$' --\" '" + scene_path("paper_fig1.json") +
          "'");
  EXPECT_EQ(r.exit_code, 36);
  // The shell that runs the command reports the signal (exit 128 + 9), or it is seen directly.
  EXPECT_TRUE(r.err.find("failed (exit 137)") != std::string::npos ||
              r.err.find("failed (killed by signal 9)") != std::string::npos)
      << r.err;
  r = run("plan --planner-cmd true '" + scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 36);
  EXPECT_EQ(r.err, "tabula plan: external planner 'true' failed (exit 0 without a plan file)\n");
  EXPECT_EQ(listing("tmp"), std::set<std::string>{});
}

TEST_F(HardeningExternalPlanner, UnsolvableFromThePlannerIsStillNoPlan) {
  const CommandRun r =
      run(std::string("plan ") + kUnsolvablePlanner + " '" + scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 11) << r.err;
  EXPECT_NE(r.out.find("no plan: unsolvable"), std::string::npos) << r.out;
  EXPECT_EQ(listing("tmp"), std::set<std::string>{});
}

TEST_F(HardeningExternalPlanner, AWorkingPlannerLeavesNoFilesEither) {
  const CommandRun r =
      run("plan --planner-cmd \"'" TABULA_BIN "' solve\" '" + scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(listing("tmp"), std::set<std::string>{});
}

}  // namespace
