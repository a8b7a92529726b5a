// Instantiating schemas: the grounded (parameter-less) twin of a lifted problem.
#include "tabula/pddl/instantiate.hpp"

#include <gtest/gtest.h>

#include "support/pddl_files.hpp"
#include "tabula/pddl/parser.hpp"
#include "tabula/pddl/writer.hpp"

namespace tabula::pddl {
namespace {

TEST(Instantiate, ExpandsQuantifiersAndReplacesCostFunctions) {
  const auto p = test::load("pddl/table-clearing/lifted/domain.pddl",
                            "pddl/table-clearing/lifted/n5-s1.pddl");
  const Action& push = p.domain.actions[1];
  ASSERT_EQ(push.name, "push");
  const Action a = instantiate_action(p.domain, p.problem, push, {"o0", "dir1"}, "push-o0-dir1");
  EXPECT_TRUE(a.parameters.empty());
  const std::string text = write_effect(a.effect);
  EXPECT_NE(text.find("(increase (total-cost) 77)"), std::string::npos) << text;
  EXPECT_EQ(text.find("?"), std::string::npos) << text;  // no variable left
  const std::string pre = write_condition(a.precondition);
  EXPECT_NE(pre.find("(not (block_push o4 o0 dir1))"), std::string::npos) << pre;
  EXPECT_NE(pre.find("(not (on o0 o3))"), std::string::npos) << pre;
}

TEST(Instantiate, WrongArgumentCountAndMissingValueAreErrors) {
  const auto p = test::load("pddl/table-clearing/lifted/domain.pddl",
                            "pddl/table-clearing/lifted/n5-s1.pddl");
  EXPECT_THROW(instantiate_action(p.domain, p.problem, p.domain.actions[1], {"o0"}, "x"),
               std::invalid_argument);
  Problem missing = p.problem;
  missing.function_values.erase(missing.function_values.begin());  // (push-cost o0 dir1)
  try {
    instantiate_action(p.domain, missing, p.domain.actions[1], {"o0", "dir1"}, "x");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no value for (push-cost o0 dir1)"), std::string::npos);
  }
}

TEST(Instantiate, GroundedTwinParsesBackAndHasOneActionPerBinding) {
  const auto p = test::load("pddl/table-clearing/lifted/domain.pddl",
                            "pddl/table-clearing/lifted/n7-s2.pddl");
  const GroundedPddl g = ground_to_parameterless(p.domain, p.problem);
  EXPECT_EQ(g.domain.actions.size(), 7u + 7u * 4u);
  EXPECT_EQ(g.domain.actions[0].name, "grasp-o0");
  EXPECT_EQ(g.domain.actions[7].name, "push-o0-dir1");
  EXPECT_TRUE(g.problem.objects.empty());
  EXPECT_EQ(g.domain.constants.size(), 7u + 4u);
  // What we write is PDDL our parser (and Fast Downward) reads.
  const Domain d = parse_domain(write_domain(g.domain), "grounded-domain.pddl");
  const Problem q = parse_problem(write_problem(g.problem), d, "grounded-problem.pddl");
  EXPECT_EQ(d.actions.size(), g.domain.actions.size());
  EXPECT_EQ(q.init.size(), p.problem.init.size());
}

}  // namespace
}  // namespace tabula::pddl
