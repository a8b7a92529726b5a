#include "tabula/planner/pruning.hpp"

#include <algorithm>

namespace tabula::planner {
namespace {

bool contains(const std::vector<FactId>& sorted, FactId f) {
  return std::binary_search(sorted.begin(), sorted.end(), f);
}

}  // namespace

SafePruning::SafePruning(const Task& task) : task_(task) {
  const std::size_t num_ops = task.operators.size();
  commit_safe_.assign(num_ops, false);
  sole_goal_achiever_of_.assign(num_ops, {});
  enabled_ = !task.has_conditional_effects;
  // A successor with fewer basic facts has no more positive derived facts (axioms are monotone in
  // their positive bodies), so useless operators stay useless unless a derived complement fact can
  // appear; commitment reasons about operators only and ignores what axioms need.
  prune_useless_ = enabled_ && task.derived_negations.empty();
  if (!enabled_ || task.has_axioms()) {
    enabled_ = prune_useless_;
    return;
  }

  const std::size_t num_facts = task.facts.size();
  std::vector<bool> added(num_facts, false), deleted(num_facts, false), goal(num_facts, false);
  std::vector<std::vector<OperatorId>> consumers(num_facts), achievers(num_facts);
  for (OperatorId o = 0; o < static_cast<OperatorId>(num_ops); ++o) {
    const Operator& op = task.operators[o];
    for (FactId f : op.add) {
      added[f] = true;
      achievers[f].push_back(o);
    }
    for (FactId f : op.del) deleted[f] = true;
    for (FactId f : op.pre) consumers[f].push_back(o);
  }
  for (FactId g : task.goal) goal[g] = true;

  for (OperatorId a = 0; a < static_cast<OperatorId>(num_ops); ++a) {
    const Operator& op = task.operators[a];
    for (FactId g : op.add) {
      if (goal[g] && achievers[g].size() == 1) sole_goal_achiever_of_[a].push_back(g);
    }
    if (sole_goal_achiever_of_[a].empty()) continue;
    // (1) its adds are permanent, (2) its deletes are permanent.
    if (std::any_of(op.add.begin(), op.add.end(), [&](FactId f) { return deleted[f]; })) continue;
    if (std::any_of(op.del.begin(), op.del.end(), [&](FactId f) { return added[f]; })) continue;
    // (3) the operators disabled by a add nothing that matters beyond a's adds.
    std::vector<bool> disabled(num_ops, false);
    std::vector<OperatorId> disabled_list;
    for (FactId f : op.del) {
      for (OperatorId b : consumers[f]) {
        if (b != a && !disabled[b]) {
          disabled[b] = true;
          disabled_list.push_back(b);
        }
      }
    }
    bool safe = true;
    for (OperatorId b : disabled_list) {
      for (FactId f : task.operators[b].add) {
        if (contains(op.add, f)) continue;
        if (goal[f] || std::any_of(consumers[f].begin(), consumers[f].end(),
                                   [&](OperatorId c) { return c != a && !disabled[c]; })) {
          safe = false;
          break;
        }
      }
      if (!safe) break;
    }
    commit_safe_[a] = safe;
  }
}

void SafePruning::prune(StateView s, std::vector<OperatorId>& applicable) {
  if (!commit(s, applicable)) drop_useless(s, applicable);
}

bool SafePruning::commit(StateView s, std::vector<OperatorId>& applicable) const {
  if (!enabled_) return false;
  for (OperatorId a : applicable) {
    if (!commit_safe_[a]) continue;
    const std::vector<FactId>& goals = sole_goal_achiever_of_[a];
    if (std::any_of(goals.begin(), goals.end(), [s](FactId g) { return !holds(s, g); })) {
      applicable.assign(1, a);
      return true;
    }
  }
  return false;
}

void SafePruning::drop_useless(StateView s, std::vector<OperatorId>& applicable) const {
  if (!enabled_ || !prune_useless_) return;
  std::erase_if(applicable, [&](OperatorId o) { return holds_all(s, task_.operators[o].add); });
}

}  // namespace tabula::planner
