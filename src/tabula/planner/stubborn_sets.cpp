#include "tabula/planner/stubborn_sets.hpp"

#include <algorithm>
#include <limits>

namespace tabula::planner {

StubbornSets::StubbornSets(const Task& task, const Options& options)
    : task_(task), options_(options) {
  active_ = !task.has_conditional_effects && !task.has_axioms();
  if (!active_) return;
  const std::size_t num_facts = task.facts.size();
  achievers_.assign(num_facts, {});
  consumers_.assign(num_facts, {});
  deleters_.assign(num_facts, {});
  for (OperatorId o = 0; o < static_cast<OperatorId>(task.operators.size()); ++o) {
    const Operator& op = task.operators[static_cast<std::size_t>(o)];
    for (FactId f : op.add) achievers_[static_cast<std::size_t>(f)].push_back(o);
    for (FactId f : op.pre) consumers_[static_cast<std::size_t>(f)].push_back(o);
    for (FactId f : op.del) deleters_[static_cast<std::size_t>(f)].push_back(o);
  }
  in_set_.assign(task.operators.size(), 0);
  applicable_.assign(task.operators.size(), 0);
}

void StubbornSets::add(const std::vector<OperatorId>& ops) {
  for (OperatorId o : ops) {
    std::uint32_t& mark = in_set_[static_cast<std::size_t>(o)];
    if (mark == stamp_) continue;
    mark = stamp_;
    queue_.push_back(o);
  }
}

bool StubbornSets::add_necessary_enabling_set(StateView s, const std::vector<FactId>& facts) {
  FactId best = -1;
  std::size_t best_size = std::numeric_limits<std::size_t>::max();
  for (FactId f : facts) {
    if (holds(s, f)) continue;
    const std::size_t size = achievers_[static_cast<std::size_t>(f)].size();
    if (size < best_size) {
      best = f;
      best_size = size;
      if (size == 0) break;  // nothing can make it true: the empty set is enough
    }
  }
  if (best < 0) return false;
  add(achievers_[static_cast<std::size_t>(best)]);
  return true;
}

void StubbornSets::prune(StateView s, std::vector<OperatorId>& applicable) {
  if (!active_ || applicable.empty()) return;
  if (stamp_ == std::numeric_limits<std::uint32_t>::max()) {
    std::fill(in_set_.begin(), in_set_.end(), 0);
    std::fill(applicable_.begin(), applicable_.end(), 0);
    stamp_ = 0;
  }
  ++stamp_;
  for (OperatorId o : applicable) applicable_[static_cast<std::size_t>(o)] = stamp_;

  queue_.clear();
  // A goal state keeps everything (the search stops there anyway).
  if (!add_necessary_enabling_set(s, task_.goal)) return;
  for (std::size_t next = 0; next < queue_.size(); ++next) {
    const OperatorId o = queue_[next];
    const Operator& op = task_.operators[static_cast<std::size_t>(o)];
    if (applicable_[static_cast<std::size_t>(o)] != stamp_) {
      add_necessary_enabling_set(s, op.pre);
      continue;
    }
    // What an applicable member disables or conflicts with (not what disables it: see the header).
    for (FactId f : op.del) {
      add(consumers_[static_cast<std::size_t>(f)]);  // o disables them
      add(achievers_[static_cast<std::size_t>(f)]);  // conflict: they add what o deletes
    }
    for (FactId f : op.add) add(deleters_[static_cast<std::size_t>(f)]);  // conflict
  }

  const std::size_t before = applicable.size();
  std::erase_if(applicable,
                [&](OperatorId o) { return in_set_[static_cast<std::size_t>(o)] != stamp_; });
  ++calls_;
  seen_ += before;
  pruned_ += before - applicable.size();
  if (options_.probe_expansions > 0 && calls_ == options_.probe_expansions &&
      static_cast<double>(pruned_) < options_.min_pruned_ratio * static_cast<double>(seen_)) {
    active_ = false;
  }
}

SafeAndStubbornPruning::SafeAndStubbornPruning(const Task& task, bool safe, bool stubborn) {
  if (safe) safe_ = std::make_unique<SafePruning>(task);
  if (stubborn) stubborn_ = std::make_unique<StubbornSets>(task);
}

void SafeAndStubbornPruning::prune(StateView s, std::vector<OperatorId>& applicable) {
  if (safe_ && safe_->commit(s, applicable)) return;
  if (stubborn_) stubborn_->prune(s, applicable);
  if (safe_) safe_->drop_useless(s, applicable);
}

}  // namespace tabula::planner
