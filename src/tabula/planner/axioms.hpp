// tabula::planner — evaluating a task's axioms (derived predicates) in a state.
//
// Semantics in task.hpp. A counting fixpoint (as for Horn clauses): every axiom counts its body
// facts that are not true yet; the true basic facts of the state count down first, then layer by
// layer the axioms at zero fire (their head becomes true and counts down the axioms that contain
// it; one of the current layer reaching zero fires at once), and after the layer its derived
// complements are set (and count down in turn). Cost per state: O(axioms + derived facts + the
// occurrences in bodies of the facts that are true), no allocation after construction.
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

  /// Counts down the axioms containing f; fires those of `layer` that reach zero.
  void fact_became_true(std::span<Word> s, FactId f, int layer);

  const Task& task_;
  std::vector<Layer> layers_;
  std::vector<FactId> derived_facts_;  ///< every derived fact (cleared before evaluation)
  std::vector<int> body_size_;         ///< per axiom
  /// Per fact: the axioms with it in their body (CSR offsets: one entry per fact, plus one).
  std::vector<int> occurrence_begin_;
  std::vector<int> occurrences_;
  // Scratch of one evaluation.
  std::vector<int> remaining_;
  std::vector<FactId> queue_;
};

}  // namespace tabula::planner
