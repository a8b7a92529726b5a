// tabula::planner — evaluating a task's axioms (derived predicates) in a state.
//
// Semantics in task.hpp. Per layer, a counting fixpoint (as for Horn clauses): an axiom whose
// body facts from lower layers and basic facts all hold waits for its same-layer body facts,
// counted down as they become true; at zero its head becomes true and is propagated. Cost per
// state: O(axioms + total body size + derived facts), no allocation after construction.
#pragma once

#include <span>
#include <vector>

#include "tabula/planner/state.hpp"
#include "tabula/planner/task.hpp"

namespace tabula::planner {

class AxiomEvaluator {
 public:
  /// The task must outlive the evaluator (it is checked: see check_task).
  explicit AxiomEvaluator(const Task& task);

  /// Whether the task has axioms at all (evaluate() is then not a no-op).
  bool active() const { return !layers_.empty(); }

  /// Recomputes every derived fact of s from its basic facts.
  void evaluate(std::span<Word> s);

 private:
  struct Layer {
    int axioms_begin = 0;
    int axioms_end = 0;
    int negations_begin = 0;
    int negations_end = 0;
  };

  const Task& task_;
  std::vector<Layer> layers_;
  std::vector<FactId> derived_facts_;  ///< every derived fact (cleared before evaluation)
  /// Per axiom: its body facts that are fixed when its layer starts (basic facts, lower layers).
  std::vector<std::vector<FactId>> fixed_body_;
  std::vector<int> same_layer_count_;  ///< per axiom: its body facts of its own layer
  /// Per derived fact: the axioms of the fact's layer that have it in their body.
  std::vector<std::vector<int>> triggers_;
  // Scratch of one evaluation.
  std::vector<int> remaining_;
  std::vector<FactId> queue_;
};

}  // namespace tabula::planner
