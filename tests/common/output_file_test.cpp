// tabula::common output files: atomic replacement, symlinks, special files, inputs, staging.
#include "tabula/common/output_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <csignal>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>

namespace tabula::common {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void put(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

mode_t mode_of(const fs::path& path) {
  struct stat st {};
  EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
  return st.st_mode;
}

/// The names in a directory (hidden ones included: a leftover temporary file shows).
std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.insert(entry.path().filename().string());
  return names;
}

/// The message of the OutputError `f` throws ("" when it throws none).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

class OutputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tabula_output_file_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(OutputFile, WritesANewFileWithTheUmaskModeAndLeavesNothingElse) {
  const mode_t mask = ::umask(022);
  write_file(dir_ / "plan", "text\n");
  ::umask(mask);
  EXPECT_EQ(slurp(dir_ / "plan"), "text\n");
  EXPECT_EQ(mode_of(dir_ / "plan") & 0777, 0644u);
  EXPECT_EQ(listing(dir_), std::set<std::string>{"plan"});
}

TEST_F(OutputFile, ReplacesAnExistingFileKeepingItsPermissions) {
  put(dir_ / "plan", "old, longer text\n");
  fs::permissions(dir_ / "plan", fs::perms(0640));
  write_file(dir_ / "plan", "new\n");
  EXPECT_EQ(slurp(dir_ / "plan"), "new\n");
  EXPECT_EQ(mode_of(dir_ / "plan") & 0777, 0640u);
  EXPECT_EQ(listing(dir_), std::set<std::string>{"plan"});
}

TEST_F(OutputFile, AUsersTmpFileIsNeverTouched) {
  put(dir_ / "plan.tmp", "mine\n");
  write_file(dir_ / "plan", "new\n");
  EXPECT_EQ(slurp(dir_ / "plan.tmp"), "mine\n");
  EXPECT_EQ(listing(dir_), (std::set<std::string>{"plan", "plan.tmp"}));
}

TEST_F(OutputFile, FollowsASymlinkAndKeepsIt) {
  fs::create_directories(dir_ / "real");
  put(dir_ / "real" / "target", "old\n");
  fs::create_symlink("real/target", dir_ / "link");
  write_file(dir_ / "link", "new\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / "link"));
  EXPECT_EQ(fs::read_symlink(dir_ / "link"), "real/target");
  EXPECT_EQ(slurp(dir_ / "real" / "target"), "new\n");
  EXPECT_EQ(listing(dir_ / "real"), std::set<std::string>{"target"});
}

TEST_F(OutputFile, ADanglingSymlinkCreatesItsTarget) {
  fs::create_symlink("made", dir_ / "link");
  write_file(dir_ / "link", "new\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / "link"));
  EXPECT_EQ(slurp(dir_ / "made"), "new\n");
}

TEST_F(OutputFile, ASymlinkLoopIsAnError) {
  fs::create_symlink("b", dir_ / "a");
  fs::create_symlink("a", dir_ / "b");
  const std::string e = error_of([&] { write_file(dir_ / "a", "x"); });
  EXPECT_NE(e.find(": cannot write: Too many levels of symbolic links"), std::string::npos) << e;
}

TEST_F(OutputFile, WritesAFifoDirectly) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = slurp(fifo); });
  write_file(fifo, "through the pipe\n");
  reader.join();
  EXPECT_EQ(received, "through the pipe\n");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(listing(dir_), std::set<std::string>{"fifo"});
}

TEST_F(OutputFile, DevNullIsWrittenAndStaysADevice) {
  EXPECT_NO_THROW(write_file("/dev/null", "discarded\n"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // Through a symlink too: the link stays.
  fs::create_symlink("/dev/null", dir_ / "null");
  EXPECT_NO_THROW(write_file(dir_ / "null", "discarded\n"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "null"));
}

TEST_F(OutputFile, DevFullIsANoSpaceError) {
  const std::string e = error_of([] { write_file("/dev/full", "x\n"); });
  EXPECT_EQ(e, "/dev/full: cannot write: No space left on device");
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST_F(OutputFile, ADirectoryIsNotAFile) {
  fs::create_directories(dir_ / "sub");
  EXPECT_EQ(error_of([&] { write_file(dir_ / "sub", "x"); }),
            (dir_ / "sub").string() + ": cannot write: Is a directory");
  EXPECT_EQ(listing(dir_), std::set<std::string>{"sub"});
}

TEST_F(OutputFile, AFailureLeavesNoTemporaryFileAndTheTargetUnchanged) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only directories";
  put(dir_ / "plan", "old\n");
  fs::permissions(dir_, fs::perms(0500));
  const std::string e = error_of([&] { write_file(dir_ / "plan", "new\n"); });
  fs::permissions(dir_, fs::perms(0700));
  EXPECT_EQ(e, (dir_ / "plan").string() + ": cannot write: Permission denied");
  EXPECT_EQ(slurp(dir_ / "plan"), "old\n");
  EXPECT_EQ(listing(dir_), std::set<std::string>{"plan"});
}

// A write that fails after the temporary file exists (the file size limit, which holds for root
// too): the temporary file goes, the target keeps its text.
TEST_F(OutputFile, AWriteFailingMidwayLeavesNoTemporaryFileAndTheTargetUnchanged) {
  put(dir_ / "plan", "old\n");
  constexpr rlim_t kLimitBytes = 4;
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto previous_handler = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of a signal
  rlimit small = saved;
  small.rlim_cur = kLimitBytes;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string e = error_of([&] { write_file(dir_ / "plan", "a longer new text\n"); });
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous_handler);
  EXPECT_EQ(e, (dir_ / "plan").string() + ": cannot write: File too large");
  EXPECT_EQ(slurp(dir_ / "plan"), "old\n");
  EXPECT_EQ(listing(dir_), std::set<std::string>{"plan"});
}

TEST_F(OutputFile, AFailingDeviceAfterStagingLeavesNoTemporaryFile) {
  put(dir_ / "plan", "old\n");
  StagedOutputs outputs;
  outputs.add_file(dir_ / "plan", "new\n");
  outputs.add_file(dir_ / "new.svg", "svg");
  outputs.add_file("/dev/full", "x");
  EXPECT_EQ(error_of([&] { outputs.commit(); }),
            "/dev/full: cannot write: No space left on device");
  EXPECT_EQ(slurp(dir_ / "plan"), "old\n");
  EXPECT_EQ(listing(dir_), std::set<std::string>{"plan"});
}

TEST_F(OutputFile, AMissingDirectoryIsTheOsMessage) {
  EXPECT_EQ(error_of([&] { write_file(dir_ / "no" / "plan", "x"); }),
            (dir_ / "no" / "plan").string() + ": cannot write: No such file or directory");
  EXPECT_EQ(listing(dir_), std::set<std::string>{});
}

TEST_F(OutputFile, AnInputIsRefusedAlsoThroughASymlinkOrAHardLink) {
  put(dir_ / "problem.pddl", "(define)\n");
  fs::create_symlink("problem.pddl", dir_ / "sym");
  fs::create_hard_link(dir_ / "problem.pddl", dir_ / "hard");
  const InputFiles inputs{dir_ / "problem.pddl", dir_ / "missing.pddl"};
  for (const char* name : {"problem.pddl", "sym", "hard"}) {
    EXPECT_EQ(error_of([&] { write_file(dir_ / name, "plan\n", inputs); }),
              (dir_ / name).string() + ": refusing to overwrite the input " +
                  (dir_ / "problem.pddl").string());
    EXPECT_NE(
        error_of([&] { remove_stale_file(dir_ / name, inputs); }).find(": refusing to overwrite"),
        std::string::npos);
  }
  EXPECT_EQ(slurp(dir_ / "problem.pddl"), "(define)\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / "sym"));
  EXPECT_EQ(fs::hard_link_count(dir_ / "problem.pddl"), 2u);
  // A missing output, or another file, is fine.
  EXPECT_NO_THROW(write_file(dir_ / "plan", "plan\n", inputs));
}

TEST_F(OutputFile, AHardLinkAtTheOutputGetsANewFileTheOtherNameKeepsTheOld) {
  put(dir_ / "plan", "old\n");
  fs::create_hard_link(dir_ / "plan", dir_ / "other");
  write_file(dir_ / "plan", "new\n");
  EXPECT_EQ(slurp(dir_ / "plan"), "new\n");
  EXPECT_EQ(slurp(dir_ / "other"), "old\n");
}

TEST_F(OutputFile, RemovesOnlyAStaleRegularFile) {
  put(dir_ / "sas_plan", "old plan\n");
  EXPECT_TRUE(remove_stale_file(dir_ / "sas_plan"));
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));
  EXPECT_FALSE(remove_stale_file(dir_ / "sas_plan"));  // missing: fine
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  EXPECT_FALSE(remove_stale_file(dir_ / "fifo"));
  EXPECT_TRUE(fs::is_fifo(dir_ / "fifo"));
  put(dir_ / "target", "kept\n");
  fs::create_symlink("target", dir_ / "link");
  EXPECT_FALSE(remove_stale_file(dir_ / "link"));
  EXPECT_EQ(slurp(dir_ / "target"), "kept\n");
  EXPECT_FALSE(remove_stale_file("/dev/null"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

bool is_out_name(std::string_view name) { return name == "a" || name == "b" || name == "c"; }

TEST_F(OutputFile, ANewDirectoryAppearsWholeWithItsParents) {
  StagedOutputs outputs;
  outputs.add_directory(dir_ / "x" / "out/", {{"a", "A"}, {"b", "B"}},
                        is_out_name);  // trailing slash
  outputs.commit();
  EXPECT_EQ(listing(dir_), std::set<std::string>{"x"});
  EXPECT_EQ(listing(dir_ / "x"), std::set<std::string>{"out"});
  EXPECT_EQ(listing(dir_ / "x" / "out"), (std::set<std::string>{"a", "b"}));
  EXPECT_EQ(slurp(dir_ / "x" / "out" / "b"), "B");
}

TEST_F(OutputFile, AnExistingDirectoryHoldsExactlyThisRunsFilesAndForeignOnes) {
  fs::create_directories(dir_ / "out");
  put(dir_ / "out" / "c", "stale");
  put(dir_ / "out" / "a", "old");
  put(dir_ / "out" / "notes.txt", "the user's");
  fs::create_directories(dir_ / "out" / "b");  // owned name, but a directory: not ours to remove
  StagedOutputs outputs;
  outputs.add_directory(dir_ / "out", {{"a", "A"}}, is_out_name);
  outputs.commit();
  EXPECT_EQ(listing(dir_ / "out"), (std::set<std::string>{"a", "b", "notes.txt"}));
  EXPECT_EQ(slurp(dir_ / "out" / "a"), "A");
  EXPECT_EQ(slurp(dir_ / "out" / "notes.txt"), "the user's");
}

TEST_F(OutputFile, OneFailedFileWritesNone) {
  // Into an existing directory: "b" is a directory, so nothing changes (a is not replaced, the
  // stale c stays, the single file is not written).
  fs::create_directories(dir_ / "out" / "b");
  put(dir_ / "out" / "a", "old");
  put(dir_ / "out" / "c", "stale");
  StagedOutputs outputs;
  outputs.add_file(dir_ / "single.svg", "svg");
  outputs.add_directory(dir_ / "out", {{"a", "A"}, {"b", "B"}}, is_out_name);
  EXPECT_EQ(error_of([&] { outputs.commit(); }),
            (dir_ / "out" / "b").string() + ": cannot write: Is a directory");
  EXPECT_EQ(listing(dir_), std::set<std::string>{"out"});
  EXPECT_EQ(listing(dir_ / "out"), (std::set<std::string>{"a", "b", "c"}));
  EXPECT_EQ(slurp(dir_ / "out" / "a"), "old");

  // A new directory with a device that fails: no directory, no temporary one, no parent.
  StagedOutputs failing;
  failing.add_directory(dir_ / "p" / "new", {{"a", "A"}}, is_out_name);
  failing.add_file("/dev/full", "x");
  EXPECT_EQ(error_of([&] { failing.commit(); }),
            "/dev/full: cannot write: No space left on device");
  EXPECT_EQ(listing(dir_), std::set<std::string>{"out"});
}

TEST_F(OutputFile, StagedInputsAreRefusedBeforeAnythingIsWritten) {
  fs::create_directories(dir_ / "out");
  put(dir_ / "out" / "b", "the input");
  put(dir_ / "out" / "c", "stale");
  StagedOutputs outputs(InputFiles{dir_ / "out" / "b"});
  outputs.add_file(dir_ / "single.svg", "svg");
  outputs.add_directory(dir_ / "out", {{"a", "A"}, {"b", "B"}}, is_out_name);
  EXPECT_EQ(error_of([&] { outputs.commit(); }), (dir_ / "out" / "b").string() +
                                                     ": refusing to overwrite the input " +
                                                     (dir_ / "out" / "b").string());
  EXPECT_EQ(listing(dir_), std::set<std::string>{"out"});
  EXPECT_EQ(listing(dir_ / "out"), (std::set<std::string>{"b", "c"}));
  EXPECT_EQ(slurp(dir_ / "out" / "b"), "the input");
}

TEST_F(OutputFile, AnOutputDirectoryThatIsAFileIsNotADirectory) {
  put(dir_ / "out", "a file");
  StagedOutputs outputs;
  outputs.add_directory(dir_ / "out/", {{"a", "A"}}, is_out_name);
  EXPECT_EQ(error_of([&] { outputs.commit(); }),
            (dir_ / "out").string() + ": cannot write: Not a directory");
  EXPECT_EQ(slurp(dir_ / "out"), "a file");
}

}  // namespace
}  // namespace tabula::common
