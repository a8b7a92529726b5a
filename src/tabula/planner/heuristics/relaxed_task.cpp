#include "tabula/planner/heuristics/relaxed_task.hpp"

#include <algorithm>
#include <iterator>

namespace tabula::planner {
namespace {

/// Builds CSR offsets and entries "for each fact, the operators listing it" from per-operator
/// fact lists (given as CSR too). Operators come out ascending because they are visited in order.
void invert(int num_facts, const std::vector<int>& op_begin, const std::vector<FactId>& op_facts,
            std::vector<int>& fact_begin, std::vector<RelaxedOperatorId>& fact_ops) {
  fact_begin.assign(static_cast<std::size_t>(num_facts) + 1, 0);
  for (FactId f : op_facts) ++fact_begin[static_cast<std::size_t>(f) + 1];
  for (std::size_t f = 0; f < static_cast<std::size_t>(num_facts); ++f) {
    fact_begin[f + 1] += fact_begin[f];
  }
  fact_ops.assign(op_facts.size(), 0);
  std::vector<int> next(fact_begin.begin(), fact_begin.end() - 1);
  const auto num_ops = static_cast<RelaxedOperatorId>(op_begin.size() - 1);
  for (RelaxedOperatorId op = 0; op < num_ops; ++op) {
    for (int i = op_begin[static_cast<std::size_t>(op)];
         i < op_begin[static_cast<std::size_t>(op) + 1]; ++i) {
      const auto f = static_cast<std::size_t>(op_facts[static_cast<std::size_t>(i)]);
      fact_ops[static_cast<std::size_t>(next[f]++)] = op;
    }
  }
}

}  // namespace

RelaxedTask::RelaxedTask(const Task& task)
    : num_task_facts_(static_cast<int>(task.facts.size())),
      num_task_operators_(static_cast<int>(task.operators.size())) {
  pre_begin_.push_back(0);
  add_begin_.push_back(0);
  std::vector<FactId> pre;
  // Complements of derived facts are not monotone in the relaxation: they are dropped from every
  // precondition (which only weakens it, so the relaxation stays a relaxation).
  std::vector<bool> dropped(task.facts.size(), false);
  for (std::size_t f = 0; f < task.facts.size(); ++f) {
    dropped[f] = task.facts[f].derived && task.facts[f].complement;
  }
  std::vector<FactId> kept;
  auto add_operator = [&](const std::vector<FactId>& full_precondition,
                          const std::vector<FactId>& adds, Cost cost, OperatorId source) {
    if (adds.empty()) return;
    kept.clear();
    for (FactId f : full_precondition) {
      if (!dropped[static_cast<std::size_t>(f)]) kept.push_back(f);
    }
    const std::vector<FactId>& precondition = kept;
    if (precondition.empty()) {
      pre_facts_.push_back(always_true_fact());
    } else {
      pre_facts_.insert(pre_facts_.end(), precondition.begin(), precondition.end());
    }
    add_facts_.insert(add_facts_.end(), adds.begin(), adds.end());
    pre_begin_.push_back(static_cast<int>(pre_facts_.size()));
    add_begin_.push_back(static_cast<int>(add_facts_.size()));
    num_preconditions_.push_back(pre_begin_.back() - pre_begin_[pre_begin_.size() - 2]);
    cost_.push_back(cost);
    source_.push_back(source);
  };

  for (OperatorId id = 0; id < num_task_operators_; ++id) {
    const Operator& op = task.operators[static_cast<std::size_t>(id)];
    add_operator(op.pre, op.add, op.cost, id);
    for (const ConditionalEffect& effect : op.conditional) {
      pre.clear();
      std::set_union(op.pre.begin(), op.pre.end(), effect.condition.begin(),
                     effect.condition.end(), std::back_inserter(pre));
      add_operator(pre, effect.add, op.cost, id);
    }
  }
  // Axioms are zero-cost operators of no task operator.
  const Cost kAxiomCost = 0;
  for (const Axiom& axiom : task.axioms) {
    add_operator(axiom.body, {axiom.head}, kAxiomCost, kNoSourceOperator);
  }
  // The artificial goal operator comes last (goal_operator() relies on it).
  const Cost kGoalOperatorCost = 0;
  add_operator(task.goal, {goal_fact()}, kGoalOperatorCost, kNoSourceOperator);

  invert(num_facts(), pre_begin_, pre_facts_, precondition_of_begin_, precondition_of_);
  invert(num_facts(), add_begin_, add_facts_, achievers_begin_, achievers_);
}

}  // namespace tabula::planner
