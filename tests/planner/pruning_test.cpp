// Safe pruning: which operators are commit-safe, and that pruning never changes the optimal cost
// (exhaustive A* with a zero heuristic on random table-clearing problems and random STRIPS tasks).
#include "tabula/planner/pruning.hpp"

#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>

#include "support/pddl_files.hpp"
#include "tabula/pddl/parser.hpp"
#include "tabula/planner/grounding.hpp"
#include "tabula/planner/search.hpp"

namespace tabula::planner {
namespace {

class ZeroHeuristic final : public Heuristic {
 public:
  Cost evaluate(StateView) override { return 0; }
  bool is_admissible() const override { return true; }
  std::string_view name() const override { return "zero"; }
};

SearchResult optimal(const Task& task, bool pruning) {
  ZeroHeuristic h;
  SafePruning safe(task);
  return search(task, h, SearchOptions{}, pruning ? &safe : nullptr);
}

TEST(SafePruning, GraspsAreCommitSafeAndPushesAreNot) {
  const auto p = test::load("pddl/table-clearing/lifted/domain.pddl",
                            "pddl/table-clearing/lifted/n7-s2.pddl");
  const Task task = ground(p.domain, p.problem);
  const SafePruning pruning(task);
  int grasps = 0;
  for (std::size_t i = 0; i < task.operators.size(); ++i) {
    const bool is_grasp = task.operators[i].name.rfind("grasp ", 0) == 0;
    EXPECT_EQ(pruning.commit_safe()[i], is_grasp) << task.operators[i].name;
    grasps += is_grasp ? 1 : 0;
  }
  EXPECT_EQ(grasps, 7);
}

TEST(SafePruning, CommitKeepsOnlyTheApplicableGraspAndUselessPushesAreDropped) {
  // o0 is free: grasping it is the only successor kept. After pushing o1, pushing it again adds
  // nothing and is dropped.
  const pddl::Domain domain =
      pddl::read_domain_file(test::data_path("pddl/table-clearing/lifted/domain.pddl"));
  std::string problem_text = R"((define (problem p) (:domain table-clearing)
    (:objects o0 o1 - obj dir1 dir2 dir3 dir4 - dir)
    (:init (block_grasp o0 o1) (= (total-cost) 0))";
  for (const char* o : {"o0", "o1"}) {
    for (const char* d : {"dir1", "dir2", "dir3", "dir4"}) {
      problem_text += std::string("(= (push-cost ") + o + " " + d + ") 1)";
    }
  }
  problem_text += ") (:goal (forall (?x - obj) (removed ?x))) (:metric minimize (total-cost)))";
  const pddl::Problem problem = pddl::parse_problem(problem_text, domain, "p.pddl");
  const Task task = ground(domain, problem);
  SafePruning pruning(task);
  PackedState s = initial_state(task);
  std::vector<OperatorId> ops;
  applicable_operators(task, s, ops);
  pruning.prune(s, ops);
  ASSERT_EQ(ops.size(), 1u);
  EXPECT_EQ(task.operators[ops[0]].name, "grasp o0");

  // Push o1 first (it is applicable in the initial state), then look at o1's pushes again.
  OperatorId push = -1;
  for (OperatorId o = 0; o < static_cast<OperatorId>(task.operators.size()); ++o) {
    if (task.operators[o].name == "push o1 dir1") push = o;
  }
  ASSERT_GE(push, 0);
  PackedState next(s.size());
  apply(task.operators[push], s, next);
  applicable_operators(task, next, ops);
  pruning.prune(next, ops);
  // Both grasps are applicable now; the first commit-safe one in operator order is kept.
  ASSERT_EQ(ops.size(), 1u);
  EXPECT_EQ(task.operators[ops[0]].name, "grasp o0");
}

TEST(SafePruning, OperatorWhoseAddAnotherDeletesIsNotCommitSafe) {
  Task task;
  task.facts = {{"(g)", false}, {"(h)", false}};
  Operator make_g{"make-g", {}, {0}, {}, {}, 1, false};
  Operator undo_g{"undo-g", {}, {1}, {0}, {}, 1, false};
  task.operators = {make_g, undo_g};
  task.goal = {0, 1};
  const SafePruning pruning(task);
  EXPECT_FALSE(pruning.commit_safe()[0]);
  EXPECT_FALSE(pruning.commit_safe()[1]);  // (h) is achieved by it alone, but it deletes (g)
}

/// A random table-clearing problem in the lifted domain's format.
std::string random_table_clearing_problem(std::mt19937& rng, int n) {
  std::bernoulli_distribution grasp_block(0.3), push_block(0.15), stack(0.15);
  const int costs[] = {1, 1, 1, 2, 3, 8, 21, 55, 149};
  std::uniform_int_distribution<int> cost_index(0, 8);
  std::ostringstream out;
  out << "(define (problem r) (:domain table-clearing) (:objects";
  for (int i = 0; i < n; ++i) out << " o" << i;
  out << " - obj dir1 dir2 dir3 dir4 - dir) (:init";
  std::vector<bool> supports(static_cast<std::size_t>(n), false);
  for (int a = 1; a < n; ++a) {
    if (stack(rng) && !supports[static_cast<std::size_t>(a - 1)]) {
      out << " (on o" << a << " o" << a - 1 << ")";
      supports[static_cast<std::size_t>(a - 1)] = true;
    }
  }
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      if (a == b) continue;
      if (grasp_block(rng)) out << " (block_grasp o" << a << " o" << b << ")";
      for (int d = 1; d <= 4; ++d) {
        if (push_block(rng)) out << " (block_push o" << a << " o" << b << " dir" << d << ")";
      }
    }
  }
  for (int a = 0; a < n; ++a) {
    for (int d = 1; d <= 4; ++d) {
      out << " (= (push-cost o" << a << " dir" << d << ") " << costs[cost_index(rng)] << ")";
    }
  }
  out << " (= (total-cost) 0)) (:goal (forall (?x - obj) (removed ?x)))"
      << " (:metric minimize (total-cost)))";
  return out.str();
}

TEST(SafePruning, NeverChangesTheOptimalCostOnRandomTableClearingProblems) {
  const pddl::Domain domain =
      pddl::read_domain_file(test::data_path("pddl/table-clearing/lifted/domain.pddl"));
  std::mt19937 rng(20261214);
  int solvable = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 3 + trial % 4;
    const pddl::Problem problem =
        pddl::parse_problem(random_table_clearing_problem(rng, n), domain, "random.pddl");
    const Task task = ground(domain, problem);
    const SearchResult full = optimal(task, false);
    const SearchResult pruned = optimal(task, true);
    ASSERT_EQ(full.status, pruned.status) << "trial " << trial;
    if (full.status == SearchStatus::Solved) {
      ++solvable;
      EXPECT_EQ(full.cost, pruned.cost) << "trial " << trial;
      EXPECT_LE(pruned.statistics.expanded, full.statistics.expanded) << "trial " << trial;
    }
  }
  EXPECT_GT(solvable, 30);  // the generator mostly makes solvable problems
}

/// A random STRIPS task over few facts (positive preconditions and goals, as after grounding).
Task random_strips_task(std::mt19937& rng) {
  constexpr int kFacts = 7;
  std::uniform_int_distribution<int> num_ops(4, 10), cost(0, 4);
  std::bernoulli_distribution in_pre(0.2), in_add(0.25), in_del(0.15), initially(0.3), goal(0.3);
  Task task;
  for (int f = 0; f < kFacts; ++f) task.facts.push_back({"(f" + std::to_string(f) + ")", false});
  const int ops = num_ops(rng);
  for (int o = 0; o < ops; ++o) {
    Operator op;
    op.name = "op" + std::to_string(o);
    for (FactId f = 0; f < kFacts; ++f) {
      if (in_pre(rng)) op.pre.push_back(f);
      if (in_add(rng)) {
        op.add.push_back(f);
      } else if (in_del(rng)) {
        op.del.push_back(f);
      }
    }
    op.cost = cost(rng);
    task.operators.push_back(op);
  }
  for (FactId f = 0; f < kFacts; ++f) {
    if (initially(rng)) task.initial.push_back(f);
    if (goal(rng)) task.goal.push_back(f);
  }
  return task;
}

TEST(SafePruning, NeverChangesTheOptimalCostOnRandomStripsTasks) {
  std::mt19937 rng(42);
  int solvable = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Task task = random_strips_task(rng);
    check_task(task);
    const SearchResult full = optimal(task, false);
    const SearchResult pruned = optimal(task, true);
    ASSERT_EQ(full.status, pruned.status) << "trial " << trial;
    if (full.status == SearchStatus::Solved) {
      ++solvable;
      EXPECT_EQ(full.cost, pruned.cost) << "trial " << trial;
    }
  }
  EXPECT_GT(solvable, 50);
}

}  // namespace
}  // namespace tabula::planner
