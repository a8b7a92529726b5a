// The README's exit-code table, `tabula --help` and cli/exit_codes.hpp list the same codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <string>

#include "exit_codes.hpp"
#include "support/cli_run.hpp"

namespace {

std::set<int> codes_in_readme() {
  const std::string readme =
      tabula::test::slurp(std::filesystem::path(TABULA_TEST_DATA_DIR) / ".." / ".." / "README.md");
  const std::size_t table = readme.find("### Exit codes");
  EXPECT_NE(table, std::string::npos);
  const std::size_t end = readme.find("\n## ", table);
  const std::string section = readme.substr(table, end - table);
  std::set<int> codes;
  const std::regex row(R"(\n\| (\d+) \| )");
  for (auto it = std::sregex_iterator(section.begin(), section.end(), row);
       it != std::sregex_iterator(); ++it) {
    EXPECT_TRUE(codes.insert(std::stoi((*it)[1])).second) << "listed twice: " << (*it)[1];
  }
  return codes;
}

TEST(ExitCodes, ReadmeTableListsExactlyTheProgramsCodes) {
  const std::set<int> program(std::begin(tabula::cli::kAllExitCodes),
                              std::end(tabula::cli::kAllExitCodes));
  EXPECT_EQ(program.size(), std::size(tabula::cli::kAllExitCodes))
      << "a code listed twice in kAllExitCodes";
  EXPECT_EQ(codes_in_readme(), program);
}

class ExitCodesHelp : public tabula::test::CliTest {};

TEST_F(ExitCodesHelp, HelpNamesEveryCode) {
  const tabula::test::CommandRun r = run("--help");
  ASSERT_EQ(r.exit_code, 0);
  std::string help = r.out;
  std::replace(help.begin(), help.end(), '\n', ' ');
  for (const int code : tabula::cli::kAllExitCodes) {
    if (code == 0) continue;
    EXPECT_NE(help.find(" " + std::to_string(code) + " "), std::string::npos)
        << code << " missing from:\n" << r.out;
  }
}

}  // namespace
