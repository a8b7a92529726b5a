#include "tabula/planner/heuristics/ff.hpp"

#include <algorithm>

namespace tabula::planner {
namespace {

/// h^add values saturate here (sums can in principle grow exponentially with the depth); far
/// below kDeadEnd, so that adding two saturated values cannot overflow.
constexpr Cost kMaxAddCost = kDeadEnd / 4;

Cost saturating_add(Cost a, Cost b) { return std::min(a + b, kMaxAddCost); }

}  // namespace

FfHeuristic::FfHeuristic(const Task& task)
    : relaxed_(task),
      fact_cost_(static_cast<std::size_t>(relaxed_.num_facts()), kDeadEnd),
      best_supporter_(static_cast<std::size_t>(relaxed_.num_facts()), kNoSupporter),
      unsatisfied_(relaxed_.num_preconditions()),
      precondition_cost_sum_(static_cast<std::size_t>(relaxed_.num_operators()), 0),
      in_plan_facts_(relaxed_.num_facts()),
      in_plan_operators_(relaxed_.num_task_operators()) {
  stack_.reserve(static_cast<std::size_t>(relaxed_.num_facts()));
}

Cost FfHeuristic::evaluate(StateView s) {
  std::fill(fact_cost_.begin(), fact_cost_.end(), kDeadEnd);
  std::fill(best_supporter_.begin(), best_supporter_.end(), kNoSupporter);
  std::copy(relaxed_.num_preconditions().begin(), relaxed_.num_preconditions().end(),
            unsatisfied_.begin());
  std::fill(precondition_cost_sum_.begin(), precondition_cost_sum_.end(), 0);
  queue_.clear();

  auto start = [this](FactId f) {
    fact_cost_[static_cast<std::size_t>(f)] = 0;
    queue_.push(0, f);
  };
  for_each_start_fact(relaxed_, s, start);

  const FactId goal = relaxed_.goal_fact();
  while (!queue_.empty()) {
    const auto [cost, fact] = queue_.pop();
    if (cost > fact_cost_[static_cast<std::size_t>(fact)]) continue;  // stale entry
    // Every fact of the relaxed plan has popped before the goal fact, with its final supporter.
    if (fact == goal) return relaxed_plan_cost();
    for (RelaxedOperatorId op : relaxed_.precondition_of(fact)) {
      const auto o = static_cast<std::size_t>(op);
      precondition_cost_sum_[o] = saturating_add(precondition_cost_sum_[o], cost);
      if (--unsatisfied_[o] != 0) continue;
      const Cost reached = saturating_add(precondition_cost_sum_[o], relaxed_.cost(op));
      for (FactId added : relaxed_.adds(op)) {
        const auto a = static_cast<std::size_t>(added);
        if (reached < fact_cost_[a]) {
          fact_cost_[a] = reached;
          best_supporter_[a] = op;
          queue_.push(reached, added);
        }
      }
    }
  }
  return kDeadEnd;
}

Cost FfHeuristic::relaxed_plan_cost() {
  in_plan_facts_.new_round();
  in_plan_operators_.new_round();
  stack_.clear();
  const FactId goal = relaxed_.goal_fact();
  in_plan_facts_.mark(goal);
  stack_.push_back(goal);
  Cost h = 0;
  while (!stack_.empty()) {
    const FactId f = stack_.back();
    stack_.pop_back();
    const RelaxedOperatorId op = best_supporter_[static_cast<std::size_t>(f)];
    if (op == kNoSupporter) continue;  // true in the state
    const OperatorId source = relaxed_.source(op);
    if (source != kNoSourceOperator && !in_plan_operators_.marked(source)) {
      in_plan_operators_.mark(source);
      h += relaxed_.cost(op);
    }
    for (FactId p : relaxed_.preconditions(op)) {
      if (!in_plan_facts_.marked(p)) {
        in_plan_facts_.mark(p);
        stack_.push_back(p);
      }
    }
  }
  return h;
}

}  // namespace tabula::planner
