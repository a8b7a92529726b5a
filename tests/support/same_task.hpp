// Test support: two grounded tasks field by field, in order (facts, operators, initial state,
// goal), the first differences named.
#pragma once

#include <gtest/gtest.h>

#include "tabula/planner/task.hpp"

namespace tabula::test {

inline void expect_same_task(const planner::Task& expected, const planner::Task& actual) {
  ASSERT_EQ(expected.facts.size(), actual.facts.size());
  for (std::size_t f = 0; f < expected.facts.size(); ++f) {
    EXPECT_EQ(expected.facts[f].name, actual.facts[f].name) << "fact " << f;
    EXPECT_EQ(expected.facts[f].complement, actual.facts[f].complement) << "fact " << f;
  }
  ASSERT_EQ(expected.operators.size(), actual.operators.size());
  for (std::size_t i = 0; i < expected.operators.size(); ++i) {
    const planner::Operator& a = expected.operators[i];
    const planner::Operator& b = actual.operators[i];
    EXPECT_EQ(a.name, b.name) << "operator " << i;
    EXPECT_EQ(a.pre, b.pre) << a.name;
    EXPECT_EQ(a.add, b.add) << a.name;
    EXPECT_EQ(a.del, b.del) << a.name;
    EXPECT_EQ(a.cost, b.cost) << a.name;
    EXPECT_EQ(a.artificial, b.artificial) << a.name;
    ASSERT_EQ(a.conditional.size(), b.conditional.size()) << a.name;
    for (std::size_t e = 0; e < a.conditional.size(); ++e) {
      EXPECT_EQ(a.conditional[e].condition, b.conditional[e].condition) << a.name;
      EXPECT_EQ(a.conditional[e].add, b.conditional[e].add) << a.name;
      EXPECT_EQ(a.conditional[e].del, b.conditional[e].del) << a.name;
    }
  }
  EXPECT_EQ(expected.initial, actual.initial);
  EXPECT_EQ(expected.goal, actual.goal);
  EXPECT_EQ(expected.has_conditional_effects, actual.has_conditional_effects);
  EXPECT_EQ(expected.uses_action_costs, actual.uses_action_costs);
}

}  // namespace tabula::test
