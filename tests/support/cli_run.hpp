// Test support: running the built tabula binary in a scratch directory, as a user would.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tabula::test {

struct CommandRun {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A fixture with a fresh scratch directory per test, where `run` executes `tabula ARGS`.
/// What a shell command prints on stdout, and its exit code (-1 when it did not exit normally).
inline CommandRun capture(const std::string& command) {
  CommandRun r;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // The process id too: two build trees' tests (or two runs) on one machine at the same time
    // must not share a directory.
    dir_ = std::filesystem::temp_directory_path() /
           ("tabula_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_suite()->name()) + "_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  CommandRun run(const std::string& args) {
    const std::filesystem::path err_file = dir_ / "stderr.txt";
    const std::string cmd = "cd '" + dir_.string() + "' && '" TABULA_BIN "' " + args + " 2>'" +
                            err_file.string() + "'";
    CommandRun r = capture(cmd);
    r.err = slurp(err_file);
    return r;
  }

  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }

  std::filesystem::path dir_;
};

}  // namespace tabula::test
