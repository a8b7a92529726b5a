#include "tabula/planner/task.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tabula::planner {
namespace {

void check_fact_list(const Task& task, const std::vector<FactId>& list, const std::string& what) {
  const auto n = static_cast<FactId>(task.facts.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (list[i] < 0 || list[i] >= n) {
      throw std::invalid_argument(what + ": fact id " + std::to_string(list[i]) + " out of range");
    }
    if (i > 0 && list[i - 1] >= list[i]) {
      throw std::invalid_argument(what + ": fact list not sorted and unique");
    }
  }
}

bool is_derived(const Task& task, FactId f) {
  return f >= 0 && f < static_cast<FactId>(task.facts.size()) && task.facts[f].derived;
}

void check_axioms(const Task& task) {
  // The layer each derived fact is computed in (positive facts by their axioms, complements by
  // their DerivedNegation); -1 for basic facts.
  std::vector<int> layer(task.facts.size(), -1);
  int previous = 0;
  for (const Axiom& a : task.axioms) {
    const std::string where =
        "axiom for " + (is_derived(task, a.head) ? task.facts[a.head].name : std::string("?"));
    check_fact_list(task, a.body, where + " body");
    if (!is_derived(task, a.head) || task.facts[a.head].complement) {
      throw std::invalid_argument(where + ": head is not a positive derived fact");
    }
    if (a.layer < previous) throw std::invalid_argument(where + ": axioms not sorted by layer");
    previous = a.layer;
    if (layer[a.head] >= 0 && layer[a.head] != a.layer) {
      throw std::invalid_argument(where + ": head derived in two layers");
    }
    layer[a.head] = a.layer;
  }
  previous = 0;
  for (const DerivedNegation& n : task.derived_negations) {
    if (!is_derived(task, n.positive) || !is_derived(task, n.negative) ||
        !task.facts[n.negative].complement || n.layer < previous) {
      throw std::invalid_argument("derived negation: facts not derived, or not sorted by layer");
    }
    previous = n.layer;
    if (layer[n.positive] >= 0 && layer[n.positive] != n.layer) {
      throw std::invalid_argument("derived negation of " + task.facts[n.positive].name +
                                  ": not in its fact's layer");
    }
    layer[n.negative] = n.layer;
  }
  for (const Axiom& a : task.axioms) {
    for (FactId f : a.body) {
      if (!task.facts[f].derived) continue;
      const bool same_layer_ok = !task.facts[f].complement && layer[f] <= a.layer;
      const bool lower = layer[f] < a.layer;
      if (!(lower || same_layer_ok)) {
        throw std::invalid_argument("axiom for " + task.facts[a.head].name + ": body fact " +
                                    task.facts[f].name +
                                    " is not of a lower layer (not stratified)");
      }
    }
  }
}

}  // namespace

void check_task(const Task& task) {
  check_fact_list(task, task.initial, "initial state");
  check_fact_list(task, task.goal, "goal");
  for (const Operator& op : task.operators) {
    const std::string where = "operator (" + op.name + ")";
    check_fact_list(task, op.pre, where + " precondition");
    check_fact_list(task, op.add, where + " add effects");
    check_fact_list(task, op.del, where + " delete effects");
    for (FactId f : op.add) {
      if (std::binary_search(op.del.begin(), op.del.end(), f)) {
        throw std::invalid_argument(where + ": fact " + task.facts[f].name + " both added and deleted");
      }
    }
    for (const ConditionalEffect& e : op.conditional) {
      check_fact_list(task, e.condition, where + " effect condition");
      check_fact_list(task, e.add, where + " conditional add effects");
      check_fact_list(task, e.del, where + " conditional delete effects");
    }
    for (FactId f : op.add) {
      if (task.facts[f].derived) {
        throw std::invalid_argument(where + ": adds derived fact " + task.facts[f].name);
      }
    }
    for (FactId f : op.del) {
      if (task.facts[f].derived) {
        throw std::invalid_argument(where + ": deletes derived fact " + task.facts[f].name);
      }
    }
    if (op.cost < 0) throw std::invalid_argument(where + ": negative cost");
    if (op.cost > kMaxActionCost) {
      throw std::invalid_argument(where + ": cost " + std::to_string(op.cost) +
                                  " beyond the planner's range 0.." +
                                  std::to_string(kMaxActionCost));
    }
  }
  check_axioms(task);
}

}  // namespace tabula::planner
