// Heuristics on real grounded tasks, over every reachable state: 0 ≤ h^max ≤ LM-cut ≤ h*, with
// h* computed exactly by a backward Dijkstra over the explicit state space; relaxed dead ends
// are real dead ends. Complement facts and zero-cost operators make these different from the
// random tasks of heuristics_crosscheck_test.
#include <gtest/gtest.h>

#include <map>
#include <queue>
#include <string>
#include <vector>

#include "support/pddl_files.hpp"
#include "tabula/planner/grounding.hpp"
#include "tabula/planner/heuristic.hpp"
#include "tabula/planner/state.hpp"

namespace tabula::planner {
namespace {

constexpr Cost kInfinity = std::numeric_limits<Cost>::max();

struct StateSpace {
  std::vector<PackedState> states;
  std::vector<std::vector<std::pair<std::size_t, Cost>>> predecessors;  // (from, cost)
  std::vector<Cost> goal_distance;
};

StateSpace explore(const Task& task, std::size_t max_states) {
  StateSpace space;
  std::map<PackedState, std::size_t> index;
  space.states.push_back(initial_state(task));
  index[space.states[0]] = 0;
  std::vector<std::vector<std::pair<std::size_t, Cost>>> successors(1);
  std::vector<OperatorId> ops;
  for (std::size_t i = 0; i < space.states.size(); ++i) {
    if (space.states.size() > max_states) throw std::runtime_error("state space too large");
    const PackedState s = space.states[i];
    applicable_operators(task, s, ops);
    for (OperatorId o : ops) {
      PackedState next(s.size());
      apply(task.operators[o], s, next);
      auto [it, inserted] = index.try_emplace(next, space.states.size());
      if (inserted) {
        space.states.push_back(next);
        successors.emplace_back();
      }
      successors[i].emplace_back(it->second, task.operators[o].cost);
    }
  }
  space.predecessors.resize(space.states.size());
  for (std::size_t i = 0; i < successors.size(); ++i) {
    for (auto [j, c] : successors[i]) space.predecessors[j].emplace_back(i, c);
  }
  // Backward Dijkstra from all goal states.
  space.goal_distance.assign(space.states.size(), kInfinity);
  using Entry = std::pair<Cost, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (std::size_t i = 0; i < space.states.size(); ++i) {
    if (is_goal(task, space.states[i])) {
      space.goal_distance[i] = 0;
      queue.emplace(0, i);
    }
  }
  while (!queue.empty()) {
    auto [d, j] = queue.top();
    queue.pop();
    if (d > space.goal_distance[j]) continue;
    for (auto [i, c] : space.predecessors[j]) {
      if (d + c < space.goal_distance[i]) {
        space.goal_distance[i] = d + c;
        queue.emplace(d + c, i);
      }
    }
  }
  return space;
}

struct Case {
  const char* domain;
  const char* problem;
  bool conditional_effects;
};

class HeuristicsOnBenchmarks : public ::testing::TestWithParam<Case> {};

TEST_P(HeuristicsOnBenchmarks, HmaxBelowLmcutBelowPerfectOnEveryReachableState) {
  const Case& c = GetParam();
  const auto p = test::load(c.domain, c.problem);
  const Task task = ground(p.domain, p.problem);
  const StateSpace space = explore(task, 200000);
  auto hmax = make_heuristic("hmax", task);
  auto blind = make_heuristic("blind", task);
  std::unique_ptr<Heuristic> lmcut;
  if (!c.conditional_effects) lmcut = make_heuristic("lmcut", task);
  std::size_t solvable = 0;
  for (std::size_t i = 0; i < space.states.size(); ++i) {
    const PackedState& s = space.states[i];
    const Cost perfect = space.goal_distance[i];
    const Cost h_max = hmax->evaluate(s);
    const Cost h_blind = blind->evaluate(s);
    if (perfect == kInfinity) continue;
    ++solvable;
    ASSERT_NE(h_max, kDeadEnd) << "state " << i << ": relaxed dead end that is solvable";
    ASSERT_GE(h_max, 0);
    ASSERT_LE(h_max, perfect) << "state " << i;
    ASSERT_LE(h_blind, perfect) << "state " << i;
    if (lmcut) {
      const Cost h_lmcut = lmcut->evaluate(s);
      ASSERT_LE(h_max, h_lmcut) << "state " << i;
      ASSERT_LE(h_lmcut, perfect) << "state " << i;
    }
  }
  EXPECT_GT(solvable, 1u);
  // The initial state's estimate must be informative on these tasks.
  EXPECT_GT(hmax->evaluate(space.states[0]), 0);
}

INSTANTIATE_TEST_SUITE_P(
    SmallTasks, HeuristicsOnBenchmarks,
    ::testing::Values(
        Case{"pddl/table-clearing/lifted/domain.pddl", "pddl/table-clearing/lifted/n5-s1.pddl", false},
        Case{"pddl/table-clearing/lifted/domain.pddl", "pddl/table-clearing/lifted/n5-s2.pddl", false},
        Case{"pddl/table-clearing/grounded/n5-s1-domain.pddl",
             "pddl/table-clearing/grounded/n5-s1.pddl", false},
        Case{"pddl/gripper/domain.pddl", "pddl/gripper/prob01.pddl", false},
        Case{"pddl/blocks/domain.pddl", "pddl/blocks/probBLOCKS-4-0.pddl", false},
        Case{"pddl/miconic/domain.pddl", "pddl/miconic/s2-0.pddl", false},
        Case{"pddl/miconic-simpleadl/domain.pddl", "pddl/miconic-simpleadl/s3-0.pddl", true}),
    [](const ::testing::TestParamInfo<Case>& test_info) {
      std::string name = std::string(test_info.param.domain) + "_" + test_info.param.problem;
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name;
    });

}  // namespace
}  // namespace tabula::planner
