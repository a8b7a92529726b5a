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
//
// Axioms (derived predicates, PDDL 2.2). Derived facts are not changed by operators: in every
// state (the initial one and after each operator) they are recomputed from the other facts. Every
// derived fact is false unless an axiom derives it; the axioms are evaluated layer by layer, each
// layer to its least fixpoint (an axiom whose body facts hold makes its head true), and after a
// layer the complement fact "(not d)" of each of its derived facts d that has one is set to the
// negation of d. An axiom's body reads only basic facts, derived facts of its own or a lower layer
// and complements of derived facts of a lower layer (stratification), so the result is unique.
// axioms.hpp evaluates them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tabula::planner {

using FactId = std::int32_t;
using OperatorId = std::int32_t;
using Cost = std::int64_t;

/// The planner's range of action costs: 0 ≤ cost ≤ kMaxActionCost = 2^31 − 1. The grounder
/// rejects a task with a cost outside it (GroundingError, unsupported: the CLI's exit 32).
///
/// Why no sum of costs the planner forms can overflow Cost (int64, max 2^63 − 1) then:
/// - g of a search node is a path in the search's registry, whose states have 32-bit ids
///   (StateId, one value reserved), so a path has at most 2^32 − 2 operators and
///   g ≤ (2^32 − 2)(2^31 − 1) < 2^63 − 2^32.
/// - Every heuristic value is at most the sum of the costs of the distinct operators it counts:
///   h^max, FF's relaxed plan and LM-cut (each cut makes at least one operator's remaining cost 0)
///   are ≤ (number of operators) · kMaxActionCost ≤ (2^31 − 1)^2 < 2^62, as OperatorId is 32-bit.
///   h^add (inside FF) can grow faster and saturates (heuristics/ff.cpp).
/// - g + W·h and g + h are formed with saturating arithmetic in the search (search.cpp).
/// - A plan's cost is a g value. A plan file read back is summed with checked arithmetic
///   (validator.cpp, plan.cpp), since a file may list any number of steps.
inline constexpr Cost kMaxActionCost = (Cost{1} << 31) - 1;

struct Fact {
  std::string name;  ///< "(on o1 o2)" or "(not (on o1 o2))", for output and debugging
  bool complement = false;  ///< true for a compiled negative fact "(not (p ...))"
  /// Computed by the axioms: a derived atom, or (with complement) the complement of one.
  bool derived = false;
};

/// head ← body: in a state where every fact of body holds, head (a derived fact) holds.
struct Axiom {
  std::vector<FactId> body;  ///< conjunction, sorted, unique
  FactId head = 0;
  int layer = 0;  ///< head's layer; body facts of the same layer are positive derived facts
};

/// After `layer` is evaluated, `negative` (a derived complement fact) is set to not `positive`.
struct DerivedNegation {
  FactId positive = 0;
  FactId negative = 0;
  int layer = 0;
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
  /// Sorted by layer. `initial` lists basic facts only: initial_state() evaluates the axioms.
  std::vector<Axiom> axioms;
  std::vector<DerivedNegation> derived_negations;  ///< sorted by layer
  bool has_conditional_effects = false;
  /// Costs come from the metric (action costs); otherwise every operator costs 1.
  bool uses_action_costs = false;

  bool has_axioms() const { return !axioms.empty() || !derived_negations.empty(); }
};

/// Consistency checks a hand-built task must pass (ids in range, lists sorted and unique,
/// costs in 0..kMaxActionCost). Throws std::invalid_argument naming the first problem.
void check_task(const Task& task);

}  // namespace tabula::planner
