// System tests of `tabula solve`: --time-limit and --memory-limit hold while parsing (exit 23 and
// 22, the message naming the stage and the file), and the summary line reports what was read.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;

using tabula::test::CommandRun;

class SolveParseLimitsCli : public tabula::test::CliTest {
 protected:
  /// A valid domain of `actions` parameter-less actions (about 150 bytes each) and a problem
  /// for it; returns the domain's path.
  std::string write_domain(int actions) {
    std::string text =
        "(define (domain big) (:requirements :strips)\n"
        "  (:constants o0 o1 o2 o3 o4 o5 o6 o7 o8 o9)\n  (:predicates (p ?x) (q ?x ?y))\n";
    for (int a = 0; a < actions; ++a) {
      const std::string x = "o" + std::to_string(a % 10);
      const std::string y = "o" + std::to_string((a / 10) % 10);
      text += "  (:action act-" + std::to_string(a) + " :parameters ()\n    :precondition (and (p " +
              x + ") (not (q " + x + " " + y + ")))\n    :effect (and (q " + x + " " + y +
              ") (not (p " + y + "))))\n";
    }
    return write("domain.pddl", text + ")\n");
  }
  std::string write_problem(int facts) {
    std::string text = "(define (problem p) (:domain big) (:init (p o1)";
    for (int i = 0; i < facts; ++i) {
      text += " (q o" + std::to_string(i % 10) + " o" + std::to_string(i / 10 % 10) + ")";
    }
    return write("problem.pddl", text + ") (:goal (q o1 o0)))\n");
  }
};

/// Big enough (~4.4 MB) that reading it takes far longer than a millisecond and needs more than
/// 1 MiB; small enough for a test.
constexpr int kBigActions = 35000;

TEST_F(SolveParseLimitsCli, TimeLimitHoldsWhileParsingTheDomain) {
  const std::string domain = write_domain(kBigActions);
  ASSERT_GT(fs::file_size(domain), 4'000'000u);
  const std::string problem = write_problem(1);
  write("sas_plan", "an old plan\n");
  const CommandRun r = run("solve --time-limit 0.001 " + domain + " " + problem);
  EXPECT_EQ(r.exit_code, 23) << r.err;
  EXPECT_NE(r.err.find("tabula solve: out of time while parsing " + domain + " (limit 0.001 s)\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));  // no plan: the old one is removed
}

TEST_F(SolveParseLimitsCli, MemoryLimitHoldsWhileParsingTheDomain) {
  const std::string domain = write_domain(kBigActions);
  const std::string problem = write_problem(1);
  const CommandRun r = run("solve --memory-limit 1 " + domain + " " + problem);
  EXPECT_EQ(r.exit_code, 22) << r.err;
  EXPECT_NE(r.err.find("tabula solve: out of memory while parsing " + domain + " (limit 1 MB)\n"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "sas_plan"));
}

TEST_F(SolveParseLimitsCli, MemoryLimitHoldsWhileParsingTheProblem) {
  const std::string domain = write_domain(1);
  const std::string problem = write_problem(200000);  // ~2.8 MB of :init
  const CommandRun r = run("solve --memory-limit 1 " + domain + " " + problem);
  EXPECT_EQ(r.exit_code, 22) << r.err;
  EXPECT_NE(r.err.find("out of memory while parsing " + problem + " (limit 1 MB)"),
            std::string::npos)
      << r.err;
}

TEST_F(SolveParseLimitsCli, GenerousLimitsSolveAndTheSummaryLineReportsTheBytesRead) {
  const std::string domain = write_domain(200);
  const std::string problem = write_problem(1);
  const CommandRun r = run("solve --time-limit 100 --memory-limit 1000 " + domain + " " + problem);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // e.g. "parse 1.2 ms (31.4 KB, 26.2 MB/s), ground ..."
  const std::uintmax_t bytes = fs::file_size(domain) + fs::file_size(problem);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.err, m, std::regex(R"(; parse [0-9.e+]+ ms \(([0-9.]+) KB(, [0-9.e+]+ MB/s)?\), ground )")))
      << r.err;
  EXPECT_NEAR(std::stod(m[1].str()), static_cast<double>(bytes) / 1000, 0.1) << r.err;
}

TEST_F(SolveParseLimitsCli, JsonReportsTheBytesReadAndTheThroughput) {
  const std::string domain = write_domain(200);
  const std::string problem = write_problem(1);
  const CommandRun r = run("solve --json --plan-file '' " + domain + " " + problem);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("parse_bytes").get<std::uintmax_t>(),
            fs::file_size(domain) + fs::file_size(problem));
  EXPECT_GE(j.at("parse_mb_per_s").get<double>(), 0.0);
  EXPECT_GE(j.at("time_ms").at("parse").get<double>(), 0.0);
}

}  // namespace
