// A fixed subset of the conformance corpus (issue 12, item 7; the whole suite is
// scripts/conformance.sh, a benchmark): six small IPC problems of different features, copied into
// tests/data/conformance/ with Fast Downward's costs.tsv. `tabula solve --validate` must solve
// each (exit 0) with exactly Fast Downward's optimal cost, and its validator must accept the plan.
#include <gtest/gtest.h>

#include <cctype>
#include <map>
#include <string>
#include <vector>

#include "support/cli_run.hpp"
#include "support/pddl_files.hpp"

namespace {

using tabula::test::CommandRun;

struct Case {
  std::string domain;   ///< the folder, as in costs.tsv
  std::string feature;  ///< why it is in the subset
};

// Each runs in well under a second (0.03-0.6 s on the loaded 2-core test machine).
const std::vector<Case> kSubset = {
    {"storage", "typing: a type declared twice, an either type in a predicate declaration"},
    {"mprime", "negative preconditions, equality, untyped"},
    {"nurikabe-opt18-adl", "conditional effects, quantifiers: LM-cut refuses, hmax is used"},
    {"openstacks-sat08-adl", "action costs, forall and imply in preconditions and effects"},
    {"zenotravel", "a variable written right after a name: (aircraft?a)"},
    {"scanalyzer-opt11-strips", "action costs (increase total-cost by constants)"},
};

class ConformanceSubsetCli : public tabula::test::CliTest,
                             public ::testing::WithParamInterface<Case> {};

std::map<std::string, std::string> reference_row(const std::string& domain) {
  for (const auto& row : tabula::test::read_tsv("conformance/costs.tsv")) {
    if (row.at("domain") == domain) return row;
  }
  ADD_FAILURE() << "no row for " << domain << " in tests/data/conformance/costs.tsv";
  return {};
}

TEST_P(ConformanceSubsetCli, SolvesWithExactlyTheReferenceCostAndValidates) {
  const Case& c = GetParam();
  const auto row = reference_row(c.domain);
  ASSERT_FALSE(row.empty());
  ASSERT_EQ(row.at("fd_status"), "solved") << c.domain;
  const std::string cost = row.at("fd_cost");
  const std::string dir = tabula::test::data_path("conformance/" + c.domain + "/");
  const CommandRun r = run("solve --validate --time-limit 30 '" + dir + row.at("domain_file") +
                           "' '" + dir + row.at("problem_file") + "'");
  ASSERT_EQ(r.exit_code, 0) << c.feature << "\n" << r.err;
  EXPECT_NE(r.err.find("tabula solve: solved, cost " + cost + " (optimal)"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("tabula solve: plan valid\n"), std::string::npos) << r.err;
  // The plan file states the same cost (unit or general, as the domain has action costs).
  EXPECT_NE(tabula::test::slurp(dir_ / "sas_plan").find("; cost = " + cost + " ("),
            std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Corpus, ConformanceSubsetCli, ::testing::ValuesIn(kSubset),
                         [](const ::testing::TestParamInfo<Case>& test_info) {
                           std::string name = test_info.param.domain;
                           for (char& ch : name) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return name;
                         });

class ConformanceFallbackCli : public tabula::test::CliTest {};

// The conditional-effects problem takes the fallback, said on stderr.
TEST_F(ConformanceFallbackCli, NurikabeFallsBackToHmax) {
  const std::string dir = tabula::test::data_path("conformance/nurikabe-opt18-adl/");
  const CommandRun r = run("solve '" + dir + "domain.pddl' '" + dir + "p01.pddl'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("tabula solve: lmcut does not handle conditional effects; using hmax "
                       "(admissible)\n"),
            std::string::npos)
      << r.err;
}

}  // namespace
