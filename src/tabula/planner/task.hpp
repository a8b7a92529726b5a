// tabula::planner — the grounded planning task: the plain data structure the search reads.
//
// Facts are binary (true/false). Negative preconditions, negative goals and negative effect
// conditions of the PDDL have been compiled into complement facts "(not (p ...))" that the
// grounder keeps in sync (an operator that adds p deletes not-p and vice versa), as Fast
// Downward's translator does, so every precondition, goal and effect condition here is a
// positive fact. Static facts are compiled away.
//
// Semantics of an operator o in state s (PDDL's): o is applicable when every fact of o.pre is true
// in s. The successor is (s \ D) ∪ A, where A = o.add ∪ the adds of every conditional effect
// whose condition holds in s, and D likewise; conditions are evaluated in s; add wins over delete.
// Costs are non-negative integers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tabula::planner {

using FactId = std::int32_t;
using OperatorId = std::int32_t;
using Cost = std::int64_t;

struct Fact {
  std::string name;  ///< "(on o1 o2)" or "(not (on o1 o2))", for output and debugging
  bool complement = false;  ///< true for a compiled negative fact "(not (p ...))"
};

struct ConditionalEffect {
  std::vector<FactId> condition;  ///< conjunction, sorted, unique
  std::vector<FactId> add;        ///< sorted, unique
  std::vector<FactId> del;        ///< sorted, unique
};

struct Operator {
  std::string name;               ///< IPC form without parentheses: "push o1 dir2"
  std::vector<FactId> pre;        ///< sorted, unique
  std::vector<FactId> add;        ///< unconditional, sorted, unique
  std::vector<FactId> del;        ///< unconditional, sorted, unique, disjoint from add
  std::vector<ConditionalEffect> conditional;
  Cost cost = 1;
  /// Artificial operators (goal achievers introduced for disjunctive goals) are part of the search
  /// but not of the plan printed for the user.
  bool artificial = false;
};

struct Task {
  std::vector<Fact> facts;
  std::vector<Operator> operators;  ///< in grounding order: schema order, then binding order
  std::vector<FactId> initial;      ///< the facts true initially, sorted
  std::vector<FactId> goal;         ///< conjunction of facts, sorted
  bool has_conditional_effects = false;
  /// Costs come from the metric (action costs); otherwise every operator costs 1.
  bool uses_action_costs = false;
};

/// Consistency checks a hand-built task must pass (ids in range, lists sorted and unique,
/// non-negative costs). Throws std::invalid_argument naming the first problem.
void check_task(const Task& task);

}  // namespace tabula::planner
