// The grounded twin written by pddl::ground_to_parameterless has the same optimal cost as the
// lifted problem, and as Fast Downward found (fd-costs.tsv).
#include <gtest/gtest.h>

#include "support/pddl_files.hpp"
#include "tabula/pddl/instantiate.hpp"
#include "tabula/pddl/parser.hpp"
#include "tabula/pddl/writer.hpp"
#include "tabula/planner/planner.hpp"
#include "tabula/planner/validator.hpp"

namespace tabula::planner {
namespace {

TEST(GroundedTwin, SameOptimalCostAsTheLiftedForm) {
  for (const auto& row : test::read_tsv("pddl/table-clearing/fd-costs.tsv")) {
    const std::string name = row.at("problem");
    if (name.rfind("n30", 0) == 0) continue;  // large files; the lifted test covers them
    const auto p = test::load("pddl/table-clearing/lifted/domain.pddl",
                              "pddl/table-clearing/lifted/" + name + ".pddl");
    const pddl::GroundedPddl g = pddl::ground_to_parameterless(p.domain, p.problem);
    const pddl::Domain d = pddl::parse_domain(pddl::write_domain(g.domain), "d.pddl");
    const pddl::Problem q = pddl::parse_problem(pddl::write_problem(g.problem), d, "p.pddl");
    const PlannerResult r = plan(d, q);
    ASSERT_EQ(r.status, SearchStatus::Solved) << name;
    EXPECT_EQ(r.cost, std::stoll(row.at("optimal_cost"))) << name;
    EXPECT_TRUE(validate_plan(d, q, r.plan, r.cost).valid) << name;
  }
}

}  // namespace
}  // namespace tabula::planner
