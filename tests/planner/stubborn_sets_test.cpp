// Strong stubborn sets: the pruned set on small hand-made tasks, the switch-off probe, and that
// pruning never changes the optimal cost (random STRIPS tasks searched exhaustively with a zero
// heuristic, alone and followed by the safe pruning; the IPC problems of tests/data/pddl).
#include "tabula/planner/stubborn_sets.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "support/pddl_files.hpp"
#include "support/sanitized_build.hpp"
#include "tabula/planner/planner.hpp"
#include "tabula/planner/pruning.hpp"
#include "tabula/planner/search.hpp"

namespace tabula::planner {
namespace {

class ZeroHeuristic final : public Heuristic {
 public:
  Cost evaluate(StateView) override { return 0; }
  bool is_admissible() const override { return true; }
  std::string_view name() const override { return "zero"; }
};

/// A task over facts named f0..f(n-1); operators are added with op().
struct TaskBuilder {
  Task task;
  explicit TaskBuilder(int num_facts) {
    for (int f = 0; f < num_facts; ++f) task.facts.push_back({"(f" + std::to_string(f) + ")", false, false});
  }
  void op(const std::string& name, std::vector<FactId> pre, std::vector<FactId> add,
          std::vector<FactId> del = {}) {
    Operator o;
    o.name = name;
    o.pre = std::move(pre);
    o.add = std::move(add);
    o.del = std::move(del);
    task.operators.push_back(std::move(o));
  }
};

/// The names of the operators applicable in the initial state that the method keeps.
std::vector<std::string> kept_initially(const Task& task, PruningMethod& method) {
  check_task(task);
  const PackedState s = initial_state(task);
  std::vector<OperatorId> ops;
  applicable_operators(task, s, ops);
  method.prune(s, ops);
  std::vector<std::string> names;
  for (OperatorId o : ops) names.push_back(task.operators[static_cast<std::size_t>(o)].name);
  return names;
}

using Names = std::vector<std::string>;

TEST(StubbornSets, IndependentGoalsAreAchievedInOneOrderOnly) {
  // Goals f0 and f1, achieved by operators that do not interfere: only one order is expanded.
  TaskBuilder b(2);
  b.op("make0", {}, {0});
  b.op("make1", {}, {1});
  b.task.goal = {0, 1};
  StubbornSets stubborn(b.task);
  EXPECT_EQ(kept_initially(b.task, stubborn), Names{"make0"});
}

TEST(StubbornSets, OperatorsThatDisableOrConflictWithAMemberAreKept) {
  // make0 deletes f2, which make1 needs (make0 disables make1): both stay.
  TaskBuilder b(3);
  b.op("make0", {}, {0}, {2});
  b.op("make1", {2}, {1});
  b.op("other", {}, {2});  // adds f2, which make0 deletes: a conflict, kept too
  b.task.initial = {2};
  b.task.goal = {0, 1};
  StubbornSets stubborn(b.task);
  EXPECT_EQ(kept_initially(b.task, stubborn), (Names{"make0", "make1", "other"}));
}

TEST(StubbornSets, AnOperatorThatOnlyDisablesAMemberIsPruned) {
  // spoil deletes make0's precondition f1, but make0 neither disables nor conflicts with spoil:
  // every plan that uses spoil before make0 can apply make0 first.
  TaskBuilder b(3);
  b.op("make0", {1}, {0});
  b.op("spoil", {}, {2}, {1});
  b.task.initial = {1};
  b.task.goal = {0};
  StubbornSets stubborn(b.task);
  EXPECT_EQ(kept_initially(b.task, stubborn), Names{"make0"});
}

TEST(StubbornSets, AnInapplicableAchieverBringsInTheAchieversOfItsMissingPrecondition) {
  // The goal f0 needs reach (precondition f1), which only enable achieves; noise is unrelated.
  TaskBuilder b(3);
  b.op("reach", {1}, {0});
  b.op("enable", {}, {1});
  b.op("noise", {}, {2});
  b.task.goal = {0};
  StubbornSets stubborn(b.task);
  EXPECT_EQ(kept_initially(b.task, stubborn), Names{"enable"});
}

TEST(StubbornSets, TheFalseGoalWithFewestAchieversIsChosen) {
  // f0 has two achievers, f1 one: the set starts from f1's.
  TaskBuilder b(2);
  b.op("make0-a", {}, {0});
  b.op("make0-b", {}, {0});
  b.op("make1", {}, {1});
  b.task.goal = {0, 1};
  StubbornSets stubborn(b.task);
  EXPECT_EQ(kept_initially(b.task, stubborn), Names{"make1"});
}

TEST(StubbornSets, AGoalNothingAchievesPrunesEverything) {
  TaskBuilder b(2);
  b.op("make0", {}, {0});
  b.task.goal = {0, 1};
  StubbornSets stubborn(b.task);
  EXPECT_TRUE(kept_initially(b.task, stubborn).empty());
}

TEST(StubbornSets, AGoalStateKeepsEverything) {
  TaskBuilder b(2);
  b.op("make1", {}, {1});
  b.task.initial = {0};
  b.task.goal = {0};
  StubbornSets stubborn(b.task);
  EXPECT_EQ(kept_initially(b.task, stubborn), Names{"make1"});
}

TEST(StubbornSets, ConditionalEffectsTurnItOff) {
  TaskBuilder b(2);
  b.op("make0", {}, {0});
  b.op("make1", {}, {1});
  b.task.operators[1].conditional.push_back({{0}, {1}, {}});
  b.task.has_conditional_effects = true;
  b.task.goal = {0, 1};
  StubbornSets stubborn(b.task);
  EXPECT_FALSE(stubborn.active());
  EXPECT_EQ(kept_initially(b.task, stubborn), (Names{"make0", "make1"}));
}

TEST(StubbornSets, TheProbeSwitchesItOffWhenTooLittleIsPruned) {
  TaskBuilder b(2);
  b.op("make0", {}, {0});
  b.op("make1", {}, {1});
  b.task.goal = {0, 1};
  // One call, in which half the applicable operators is pruned; asking for more switches it off.
  StubbornSets::Options options;
  options.probe_expansions = 1;
  options.min_pruned_ratio = 0.75;
  StubbornSets strict(b.task, options);
  EXPECT_EQ(kept_initially(b.task, strict), Names{"make0"});
  EXPECT_FALSE(strict.active());
  EXPECT_EQ(kept_initially(b.task, strict), (Names{"make0", "make1"}));

  options.min_pruned_ratio = 0.5;
  StubbornSets lenient(b.task, options);
  EXPECT_EQ(kept_initially(b.task, lenient), Names{"make0"});
  EXPECT_TRUE(lenient.active());
  EXPECT_EQ(kept_initially(b.task, lenient), Names{"make0"});
}

/// A random STRIPS task over few facts (positive preconditions and goals, as after grounding).
Task random_strips_task(std::mt19937& rng) {
  constexpr int kFacts = 7;
  std::uniform_int_distribution<int> num_ops(4, 14), cost(1, 4);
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

TEST(StubbornSets, NeverChangeTheOptimalCostOnRandomStripsTasks) {
  std::mt19937 rng(20261218);
  int solvable = 0;
  int pruned_some = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const Task task = random_strips_task(rng);
    check_task(task);
    ZeroHeuristic h;
    const SearchResult full = search(task, h, SearchOptions{});
    StubbornSets::Options always_on;
    always_on.probe_expansions = 0;
    StubbornSets stubborn(task, always_on);
    const SearchResult alone = search(task, h, SearchOptions{}, &stubborn);
    SafeAndStubbornPruning both(task, /*safe=*/true, /*stubborn=*/true);
    const SearchResult combined = search(task, h, SearchOptions{}, &both);
    ASSERT_EQ(full.status, alone.status) << "trial " << trial;
    ASSERT_EQ(full.status, combined.status) << "trial " << trial;
    if (full.status == SearchStatus::Solved) {
      ++solvable;
      EXPECT_EQ(full.cost, alone.cost) << "trial " << trial;
      EXPECT_EQ(full.cost, combined.cost) << "trial " << trial;
    }
    pruned_some += alone.statistics.pruned > 0 ? 1 : 0;
  }
  EXPECT_GT(solvable, 800);
  // The comparison means something: dropping "o disables b" from the closure fails here (3 of
  // the 5000 trials).
  EXPECT_GT(pruned_some, 500);
}

TEST(StubbornSets, KeepTheKnownOptimalCostsOfTheBundledIpcProblems) {
  // Every third problem under the sanitizers (support/sanitized_build.hpp).
  const int every = test::cases(1, 3);
  int index = 0;
  for (const auto& row : test::read_tsv("pddl/optimal-costs.tsv")) {
    if (index++ % every != 0) continue;
    const std::string& domain = row.at("domain");
    const auto p = test::load("pddl/" + domain + "/domain.pddl",
                              "pddl/" + domain + "/" + row.at("problem") + ".pddl");
    PlannerOptions options;
    options.heuristic = "lmcut";
    options.fallback_heuristic = "hmax";  // conditional effects (where stubborn sets are off)
    options.safe_pruning = false;
    options.stubborn_sets = true;
    const PlannerResult stubborn_only = plan(p.domain, p.problem, options);
    options.safe_pruning = true;
    const PlannerResult both = plan(p.domain, p.problem, options);
    const Cost expected = std::stoll(row.at("optimal_cost"));
    ASSERT_EQ(stubborn_only.status, SearchStatus::Solved) << domain << " " << row.at("problem");
    ASSERT_EQ(both.status, SearchStatus::Solved) << domain << " " << row.at("problem");
    EXPECT_EQ(stubborn_only.cost, expected) << domain << " " << row.at("problem");
    EXPECT_EQ(both.cost, expected) << domain << " " << row.at("problem");
  }
}

}  // namespace
}  // namespace tabula::planner
