#include "tabula/planner/axioms.hpp"

#include <algorithm>
#include <cstddef>

namespace tabula::planner {
namespace {

/// An axiom not waiting for anything (its fixed body is false, or it has fired).
constexpr int kInactive = -1;

}  // namespace

AxiomEvaluator::AxiomEvaluator(const Task& task)
    : task_(task), triggers_(task.facts.size()), remaining_(task.axioms.size(), kInactive) {
  for (std::size_t f = 0; f < task.facts.size(); ++f) {
    if (task.facts[f].derived) derived_facts_.push_back(static_cast<FactId>(f));
  }
  if (!task.has_axioms()) return;
  // The layer of each positive derived fact (-1: no axiom derives it, so it is always false).
  std::vector<int> fact_layer(task.facts.size(), -1);
  for (const Axiom& a : task.axioms) fact_layer[static_cast<std::size_t>(a.head)] = a.layer;
  int num_layers = 0;
  for (const Axiom& a : task.axioms) num_layers = std::max(num_layers, a.layer + 1);
  for (const DerivedNegation& n : task.derived_negations) {
    num_layers = std::max(num_layers, n.layer + 1);
  }
  layers_.assign(static_cast<std::size_t>(num_layers), Layer{});
  fixed_body_.resize(task.axioms.size());
  same_layer_count_.assign(task.axioms.size(), 0);
  // Axioms and negations are sorted by layer: each layer is a contiguous range of both.
  for (int l = 0, a = 0, n = 0; l < num_layers; ++l) {
    Layer& layer = layers_[static_cast<std::size_t>(l)];
    layer.axioms_begin = a;
    while (a < static_cast<int>(task.axioms.size()) && task.axioms[a].layer == l) ++a;
    layer.axioms_end = a;
    layer.negations_begin = n;
    while (n < static_cast<int>(task.derived_negations.size()) &&
           task.derived_negations[n].layer == l) {
      ++n;
    }
    layer.negations_end = n;
  }
  for (std::size_t i = 0; i < task.axioms.size(); ++i) {
    const Axiom& a = task.axioms[i];
    for (FactId f : a.body) {
      const Fact& fact = task.facts[static_cast<std::size_t>(f)];
      if (fact.derived && !fact.complement && fact_layer[static_cast<std::size_t>(f)] == a.layer) {
        ++same_layer_count_[i];
        triggers_[static_cast<std::size_t>(f)].push_back(static_cast<int>(i));
      } else {
        fixed_body_[i].push_back(f);
      }
    }
  }
  queue_.reserve(task.facts.size());
}

void AxiomEvaluator::evaluate(std::span<Word> s) {
  if (layers_.empty()) return;
  for (FactId f : derived_facts_) clear_fact(s, f);
  for (const Layer& layer : layers_) {
    queue_.clear();
    for (int i = layer.axioms_begin; i < layer.axioms_end; ++i) {
      const auto index = static_cast<std::size_t>(i);
      const Axiom& a = task_.axioms[index];
      if (!holds_all(s, fixed_body_[index])) {
        remaining_[index] = kInactive;
        continue;
      }
      remaining_[index] = same_layer_count_[index];
      if (remaining_[index] == 0 && !holds(s, a.head)) {
        set_fact(s, a.head);
        queue_.push_back(a.head);
      }
    }
    while (!queue_.empty()) {
      const FactId f = queue_.back();
      queue_.pop_back();
      for (int i : triggers_[static_cast<std::size_t>(f)]) {
        int& r = remaining_[static_cast<std::size_t>(i)];
        if (r <= 0) continue;  // inactive, or fired already
        if (--r != 0) continue;
        const FactId head = task_.axioms[static_cast<std::size_t>(i)].head;
        if (holds(s, head)) continue;
        set_fact(s, head);
        queue_.push_back(head);
      }
    }
    for (int i = layer.negations_begin; i < layer.negations_end; ++i) {
      const DerivedNegation& n = task_.derived_negations[static_cast<std::size_t>(i)];
      if (!holds(s, n.positive)) set_fact(s, n.negative);
    }
  }
}

}  // namespace tabula::planner
