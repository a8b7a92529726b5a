// System tests of the two programs (README, "Start-up"): the core `tabula` runs `solve` with only
// the planner linked and hands everything else to the full program (TABULA_FULL_BIN) with the
// same arguments; what people see must not depend on which of the two answered.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "errors.hpp"
#include "exit_codes.hpp"
#include "support/bundled_scenes.hpp"
#include "support/cli_run.hpp"
#include "support/pddl_files.hpp"
#include "tabula/planner/grounding.hpp"
#include "tabula/scene/scene_io.hpp"

namespace {

namespace fs = std::filesystem;

using tabula::test::CommandRun;
using tabula::test::capture;
using tabula::test::slurp;


class StartupCli : public tabula::test::CliTest {
 protected:
  /// `PROGRAM ARGS` run in the scratch directory, as CliTest::run runs the core.
  CommandRun run_program(const fs::path& program, const std::string& args) {
    const fs::path err_file = dir_ / "stderr.txt";
    CommandRun r = capture("cd '" + dir_.string() + "' && '" + program.string() + "' " + args +
                           " 2>'" + err_file.string() + "'");
    r.err = slurp(err_file);
    return r;
  }

  std::string gripper() const {
    return "'" + tabula::test::data_path("pddl/gripper/domain.pddl") + "' '" +
           tabula::test::data_path("pddl/gripper/prob01.pddl") + "'";
  }
};

// The brief's own check: the help the core prints is the full program's, byte for byte.
TEST_F(StartupCli, SolveHelpIsTheFullProgramsHelp) {
  const CommandRun core = run_program(TABULA_BIN, "solve --help");
  const CommandRun full = run_program(TABULA_FULL_BIN, "solve --help");
  EXPECT_EQ(core.exit_code, 0) << core.err;
  EXPECT_EQ(full.exit_code, 0) << full.err;
  EXPECT_NE(core.out.find("Usage: tabula solve [OPTIONS] domain problem [plan]"), std::string::npos)
      << core.out;
  EXPECT_NE(core.out.find("--heuristic"), std::string::npos) << core.out;
  EXPECT_EQ(core.out, full.out);
  EXPECT_EQ(core.err, full.err);
}

// Handed over or answered by the core, every command line gets the same stdout, stderr and exit
// code (the ones with timings in their summary are compared below without it).
TEST_F(StartupCli, TheCoreAnswersAsTheFullProgram) {
  write("empty-domain.pddl", "(define (domain empty))\n");
  write("empty-problem.pddl", "(define (problem p) (:domain empty) (:init) (:goal (and)))\n");
  write("bad-domain.pddl", "(define (domain bad) (:action))\n");
  const std::vector<std::string> command_lines = {
      "", "--help", "--version", "--help-all", "frobnicate", "solve", "solve --version",
      "solve --search nope " + gripper(), "solve " + gripper() + " one.plan two.plan",
      "solve " + gripper() + " p --plan-file q", "solve missing.pddl missing.pddl",
      "solve bad-domain.pddl empty-problem.pddl", "solve --weight 0 " + gripper(),
      "solve " + gripper() + " plan", "plan --help", "generate --objects 2 --seed 1",
      "clear"};
  for (const std::string& args : command_lines) {
    const CommandRun core = run_program(TABULA_BIN, args);
    const CommandRun full = run_program(TABULA_FULL_BIN, args);
    EXPECT_EQ(core.exit_code, full.exit_code) << "tabula " << args << "\n" << core.err;
    EXPECT_EQ(core.out, full.out) << "tabula " << args;
    if (args.find("gripper") == std::string::npos || core.exit_code != 0) {
      EXPECT_EQ(core.err, full.err) << "tabula " << args;
    }
  }
  EXPECT_EQ(run_program(TABULA_BIN, "solve bad-domain.pddl empty-problem.pddl").exit_code, 31);
  EXPECT_EQ(run_program(TABULA_BIN, "frobnicate").exit_code, 30);
  const CommandRun empty = run_program(TABULA_BIN, "solve empty-domain.pddl empty-problem.pddl");
  EXPECT_EQ(empty.exit_code, 0) << empty.err;
  EXPECT_EQ(empty.out, "; cost = 0 (unit cost)\n");
}

// The core solves on its own: copied somewhere without the full program, `solve` still works,
// and anything else says which program is missing, with exit 35.
TEST_F(StartupCli, SolveNeedsNoFullProgramAndTheRestSaysItIsMissing) {
  const fs::path bin = dir_ / "bin";
  fs::create_directories(bin);
  fs::copy_file(TABULA_BIN, bin / "tabula");
  const CommandRun solved = run_program(bin / "tabula", "solve " + gripper());
  EXPECT_EQ(solved.exit_code, 0) << solved.err;
  EXPECT_NE(solved.out.find("; cost = 11 (unit cost)\n"), std::string::npos) << solved.out;
  EXPECT_TRUE(fs::exists(dir_ / "sas_plan"));

  // Where the full program is expected: as far from the core as in the build tree.
  const fs::path from_core =
      fs::path(TABULA_FULL_BIN).lexically_relative(fs::path(TABULA_BIN).parent_path());
  const std::string expected =
      "tabula: cannot run " + (fs::canonical(bin) / from_core).lexically_normal().string() +
      ": No such file or directory\n";
  for (const char* args : {"--version", "plan x.json", "solve", "solve --search nope a b"}) {
    const CommandRun missing = run_program(bin / "tabula", args);
    EXPECT_EQ(missing.exit_code, 35) << args;
    EXPECT_EQ(missing.err, expected) << args;
    EXPECT_EQ(missing.out, "") << args;
  }
}

// The point of the split: the core does not load the geometry libraries (the full program does,
// so the check can tell).
TEST_F(StartupCli, TheCoreLinksNoGeometryLibrary) {
  const CommandRun core = capture("ldd '" TABULA_BIN "' 2>&1");
  const CommandRun full = capture("ldd '" TABULA_FULL_BIN "' 2>&1");
  ASSERT_EQ(full.exit_code, 0) << full.out;
  for (const char* library : {"libfcl", "libccd", "liboctomap", "liboctomath", "liborocos-kdl",
                              "liburdfdom", "libconsole_bridge", "libtinyxml"}) {
    EXPECT_EQ(core.out.find(library), std::string::npos) << library << "\n" << core.out;
  }
  EXPECT_NE(full.out.find("libfcl"), std::string::npos) << full.out;
  EXPECT_NE(full.out.find("liborocos-kdl"), std::string::npos) << full.out;
}

// PCL (and VTK, which pcl_io brings) is a module the full program loads when it meets a cloud
// (perception/pcl_module.hpp): a scene is planned without it, a cloud is perceived with it.
// glibc's LD_DEBUG=libs names every library the dynamic loader initialises, dlopen'ed or not.
TEST_F(StartupCli, TheFullProgramLoadsPclOnlyForACloud) {
  const CommandRun linked = capture("ldd '" TABULA_FULL_BIN "' 2>&1");
  ASSERT_EQ(linked.exit_code, 0) << linked.out;
  EXPECT_EQ(linked.out.find("libpcl"), std::string::npos) << linked.out;
  EXPECT_EQ(linked.out.find("libvtk"), std::string::npos) << linked.out;

  const std::string scene_file = tabula::test::bundled_scene_path("paper_fig1.json");
  const CommandRun scene =
      run_program("env", "LD_DEBUG=libs '" TABULA_FULL_BIN "' plan '" + scene_file + "'");
  EXPECT_EQ(scene.exit_code, 0) << scene.err;
  EXPECT_NE(scene.err.find("liborocos-kdl"), std::string::npos) << scene.err;  // LD_DEBUG works
  EXPECT_EQ(scene.err.find("libpcl"), std::string::npos) << scene.err;
  EXPECT_EQ(scene.err.find("tabula-pcl.so"), std::string::npos) << scene.err;

  const CommandRun cloud = run_program(
      "env", "LD_DEBUG=libs '" TABULA_FULL_BIN "' perceive '" +
                 tabula::test::data_path("clouds/milk_cartoon_all_small_clorox.pcd") + "'");
  EXPECT_EQ(cloud.exit_code, 0) << cloud.err;
  EXPECT_NE(cloud.out.find("\"objects\""), std::string::npos) << cloud.out;
  EXPECT_NE(cloud.err.find("tabula-pcl.so"), std::string::npos) << cloud.err;
  EXPECT_NE(cloud.err.find("libpcl_io"), std::string::npos) << cloud.err;
}

// The full program copied where no PCL module is (nor at the configured prefix, on a machine
// where tabula is not installed there): a scene is planned, a cloud is exit 35 naming the paths
// tried; TABULA_PCL_MODULE names the module's file wherever it is.
TEST_F(StartupCli, WithoutThePclModuleACloudIsExit35AndTheVariableFindsIt) {
  const fs::path installed = fs::path(TABULA_FULL_BIN).parent_path() / "tabula-pcl.so";
  const fs::path prefix_module =
      fs::path("/usr/local") / "libexec" / "tabula" / "tabula-pcl.so";  // the default prefix
  if (fs::exists(prefix_module)) GTEST_SKIP() << "a module is installed at " << prefix_module;
  const fs::path dir = dir_ / "libexec" / "tabula";
  fs::create_directories(dir);
  fs::copy_file(TABULA_FULL_BIN, dir / "tabula-full");
  const std::string cloud =
      "'" + tabula::test::data_path("clouds/milk_cartoon_all_small_clorox.pcd") + "'";
  const CommandRun scene = run_program(
      dir / "tabula-full", "plan '" + tabula::test::bundled_scene_path("paper_fig1.json") + "'");
  EXPECT_EQ(scene.exit_code, 0) << scene.err;
  const CommandRun missing = run_program(dir / "tabula-full", "perceive " + cloud);
  EXPECT_EQ(missing.exit_code, 35) << missing.err;
  EXPECT_NE(missing.err.find("perception needs tabula's PCL module (tabula-pcl.so): tried "),
            std::string::npos)
      << missing.err;
  EXPECT_NE(missing.err.find((dir / "tabula-pcl.so").string() + " (no such file)"),
            std::string::npos)
      << missing.err;
  EXPECT_EQ(missing.out, "");
  const CommandRun found = run_program(
      "env", "TABULA_PCL_MODULE='" + installed.string() + "' '" + (dir / "tabula-full").string() +
                 "' perceive " + cloud);
  EXPECT_EQ(found.exit_code, 0) << found.err;
  EXPECT_NE(found.out.find("\"objects\""), std::string::npos) << found.out;
}

// One mapping in two parts: the core's (planning, files, fallbacks) knows no geometry exception,
// the full program's adds them, and neither part maps what the other does.
TEST(ErrorMapping, TheGeometryPartIsOnlyInTheFullProgram) {
  using tabula::cli::report_exception;
  const auto scene_error =
      std::make_exception_ptr(tabula::scene::SceneError("s.json: objects[0]: off the table"));
  EXPECT_EQ(report_exception("test", scene_error, nullptr), tabula::cli::kInternalError);
  EXPECT_EQ(report_exception("test", scene_error, tabula::cli::map_geometry_exception),
            tabula::cli::kInputError);
  EXPECT_EQ(report_exception("test", scene_error), tabula::cli::kInputError);

  const auto out_of_time = std::make_exception_ptr(tabula::planner::GroundingLimitExceeded(
      tabula::planner::GroundingLimitExceeded::Limit::Time));
  EXPECT_FALSE(tabula::cli::map_geometry_exception(out_of_time).has_value());
  EXPECT_EQ(report_exception("test", out_of_time, nullptr), tabula::cli::kOutOfTime);
  EXPECT_EQ(report_exception("test", out_of_time), tabula::cli::kOutOfTime);
}

}  // namespace
