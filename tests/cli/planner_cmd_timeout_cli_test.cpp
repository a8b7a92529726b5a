// System tests of `tabula plan --planner-cmd CMD --time-limit T` (issue 12): an external planner
// still running at the limit is killed with everything it started (exit 23); one that ends by
// itself takes its leftover children with it; so does tabula ended by a signal; its files never
// stay; a planner that finishes in time is unaffected.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;

using tabula::test::CommandRun;
using tabula::test::slurp;

std::string scene_path(const std::string& name) { return tabula::test::bundled_scene_path(name); }

/// How long a killed process may take to disappear (signal delivery and reaping by init) before
/// the test calls it still running: generous, since the machine may be loaded.
constexpr auto kMaxWaitForExit = std::chrono::seconds(10);

/// A stand-in planner that never finishes by itself: it starts a sleeping child, writes both
/// process ids into the current directory, then waits. Exits 0 only if someone kills its
/// sleep, and then without a plan (so that is not a success either).
const char* const kSleepingPlanner = R"(#!/bin/sh
sleep 300 &
echo $! > child.pid
echo $$ > planner.pid
wait
)";

/// A stand-in planner that fails at once but leaves a sleeping child behind.
const char* const kLeavingPlanner = R"(#!/bin/sh
sleep 300 &
echo $! > child.pid
echo leaving a child behind
exit 5
)";

class PlannerCmdTimeoutCli : public tabula::test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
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
    CliTest::TearDown();
  }

  /// An executable script in the scratch directory; its path.
  std::string script(const std::string& name, const std::string& text) {
    const std::string path = write(name, text);
    fs::permissions(path, fs::perms::owner_all);
    return path;
  }

  /// The names in DIR/tmp, where the external planner's files go.
  std::set<std::string> temporary_files() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_ / "tmp")) {
      names.insert(entry.path().filename().string());
    }
    return names;
  }

  /// Whether the process whose id is in FILE (in the scratch directory) still runs: it exists
  /// and is not a zombie. Waits up to kMaxWaitForExit for it to go.
  bool still_running(const std::string& file) const {
    const std::string text = slurp(dir_ / file);
    EXPECT_FALSE(text.empty()) << file << " was not written";
    if (text.empty()) return false;
    const fs::path stat = fs::path("/proc") / std::to_string(std::stol(text)) / "stat";
    const auto until = std::chrono::steady_clock::now() + kMaxWaitForExit;
    for (;;) {
      const std::string line = slurp(stat);
      const std::size_t paren = line.rfind(')');
      const bool running = paren != std::string::npos && paren + 2 < line.size() &&
                           line[paren + 2] != 'Z';
      if (!running || std::chrono::steady_clock::now() > until) return running;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  std::optional<std::string> old_tmpdir_;
};

TEST_F(PlannerCmdTimeoutCli, APlannerStillRunningAtTheLimitIsKilledWithItsChildren) {
  const std::string planner = script("planner.sh", kSleepingPlanner);
  const CommandRun r = run("plan --planner-cmd '" + planner + "' --time-limit 0.5 '" +
                           scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 23) << r.err;
  EXPECT_EQ(r.err, "tabula plan: out of time while planning (external planner '" + planner +
                       "') (limit 0.5 s)\n");
  EXPECT_NE(r.out.find("no plan: out of time"), std::string::npos) << r.out;
  EXPECT_FALSE(still_running("planner.pid"));
  EXPECT_FALSE(still_running("child.pid"));
  EXPECT_EQ(temporary_files(), std::set<std::string>{});
}

TEST_F(PlannerCmdTimeoutCli, TabulaStoppedBySigtermTakesThePlannerWithIt) {
  // The planner runs in a process group of its own (the terminal's signals do not reach it):
  // tabula, ended by a signal while it waits, kills the planner's group and removes its files,
  // then ends by that signal. SIGTERM, since a shell's background job ignores SIGINT. The
  // limit only bounds the test if this fails.
  const std::string planner = script("planner.sh", kSleepingPlanner);
  const CommandRun r = tabula::test::capture(
      "cd '" + dir_.string() + "' && { '" TABULA_BIN "' plan --planner-cmd '" + planner +
      "' --time-limit 60 '" + scene_path("paper_fig1.json") +
      "' >/dev/null 2>stderr.txt & pid=$!; while [ ! -s planner.pid ]; do sleep 0.05; done; "
      "kill -TERM $pid; wait $pid; echo $?; }");
  EXPECT_EQ(r.out, "143\n");  // 128 + SIGTERM: tabula ended by the signal
  EXPECT_FALSE(still_running("planner.pid"));
  EXPECT_FALSE(still_running("child.pid"));
  EXPECT_EQ(temporary_files(), std::set<std::string>{});
}

TEST_F(PlannerCmdTimeoutCli, APlannerThatEndsTakesTheChildrenItLeftWithIt) {
  const std::string planner = script("planner.sh", kLeavingPlanner);
  const CommandRun r = run("plan --planner-cmd '" + planner + "' --time-limit 60 '" +
                           scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 36) << r.err;
  EXPECT_EQ(r.err, "tabula plan: external planner '" + planner +
                       "' failed (exit 5): leaving a child behind\n");
  EXPECT_FALSE(still_running("child.pid"));
  EXPECT_EQ(temporary_files(), std::set<std::string>{});
}

TEST_F(PlannerCmdTimeoutCli, APlannerDoneInTimeIsUnaffected) {
  const CommandRun r = run("plan --planner-cmd \"'" TABULA_BIN "' solve\" --time-limit 60 '" +
                           scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("plan: "), std::string::npos) << r.out;
  EXPECT_EQ(temporary_files(), std::set<std::string>{});
}

TEST_F(PlannerCmdTimeoutCli, TheBuiltInPlannerTakesTheLimitToo) {
  const CommandRun r =
      run("plan --time-limit 60 '" + scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(optimal)"), std::string::npos) << r.out;
}

TEST_F(PlannerCmdTimeoutCli, ALimitThatIsNotAPositiveNumberIsABadCommandLine) {
  for (const char* bad : {"0", "-1", "nan", "inf", "abc"}) {
    const CommandRun r = run("plan --planner-cmd true --time-limit " + std::string(bad) + " '" +
                             scene_path("paper_fig1.json") + "'");
    EXPECT_EQ(r.exit_code, 30) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--time-limit"), std::string::npos) << bad << ": " << r.err;
  }
  EXPECT_EQ(temporary_files(), std::set<std::string>{});
}

}  // namespace
