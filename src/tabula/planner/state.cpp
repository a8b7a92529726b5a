#include "tabula/planner/state.hpp"

#include <algorithm>
#include <bit>

#include "tabula/planner/axioms.hpp"

namespace tabula::planner {

bool holds_all(StateView s, const std::vector<FactId>& facts) {
  return std::all_of(facts.begin(), facts.end(), [s](FactId f) { return holds(s, f); });
}

PackedState initial_state(const Task& task) {
  PackedState s(words_for(static_cast<int>(task.facts.size())), 0);
  for (FactId f : task.initial) set_fact(s, f);
  if (task.has_axioms()) AxiomEvaluator(task).evaluate(s);
  return s;
}

bool is_goal(const Task& task, StateView s) { return holds_all(s, task.goal); }

bool is_applicable(const Operator& op, StateView s) { return holds_all(s, op.pre); }

void apply(const Operator& op, StateView s, std::span<Word> out) {
  std::copy(s.begin(), s.end(), out.begin());
  // PDDL semantics: all conditions are read in s; deletes first, then adds (add wins).
  for (FactId f : op.del) clear_fact(out, f);
  for (const ConditionalEffect& e : op.conditional) {
    if (holds_all(s, e.condition)) {
      for (FactId f : e.del) clear_fact(out, f);
    }
  }
  for (FactId f : op.add) set_fact(out, f);
  for (const ConditionalEffect& e : op.conditional) {
    if (holds_all(s, e.condition)) {
      for (FactId f : e.add) set_fact(out, f);
    }
  }
}

std::vector<FactId> true_facts(StateView s, int num_facts) {
  std::vector<FactId> result;
  for (std::size_t w = 0; w < s.size(); ++w) {
    Word bits = s[w];
    while (bits != 0) {
      const int b = std::countr_zero(bits);
      const auto f = static_cast<FactId>(w * 64 + static_cast<std::size_t>(b));
      if (f < num_facts) result.push_back(f);
      bits &= bits - 1;
    }
  }
  return result;
}

void applicable_operators(const Task& task, StateView s, std::vector<OperatorId>& out) {
  out.clear();
  const auto n = static_cast<OperatorId>(task.operators.size());
  for (OperatorId i = 0; i < n; ++i) {
    if (is_applicable(task.operators[i], s)) out.push_back(i);
  }
}

}  // namespace tabula::planner
