#include "tabula/planner/axioms.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>

namespace tabula::planner {

AxiomEvaluator::AxiomEvaluator(const Task& task)
    : task_(task), body_size_(task.axioms.size(), 0), remaining_(task.axioms.size(), 0) {
  for (std::size_t f = 0; f < task.facts.size(); ++f) {
    if (task.facts[f].derived) derived_facts_.push_back(static_cast<FactId>(f));
  }
  if (!task.has_axioms()) return;
  int num_layers = 0;
  for (const Axiom& a : task.axioms) num_layers = std::max(num_layers, a.layer + 1);
  for (const DerivedNegation& n : task.derived_negations) {
    num_layers = std::max(num_layers, n.layer + 1);
  }
  layers_.assign(static_cast<std::size_t>(num_layers), Layer{});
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
  occurrence_begin_.assign(task.facts.size() + 1, 0);
  for (std::size_t i = 0; i < task.axioms.size(); ++i) {
    body_size_[i] = static_cast<int>(task.axioms[i].body.size());
    for (FactId f : task.axioms[i].body) ++occurrence_begin_[static_cast<std::size_t>(f) + 1];
  }
  for (std::size_t f = 0; f < task.facts.size(); ++f) {
    occurrence_begin_[f + 1] += occurrence_begin_[f];
  }
  occurrences_.assign(static_cast<std::size_t>(occurrence_begin_.back()), 0);
  std::vector<int> next(occurrence_begin_.begin(), occurrence_begin_.end() - 1);
  for (std::size_t i = 0; i < task.axioms.size(); ++i) {
    for (FactId f : task.axioms[i].body) {
      int& slot = next[static_cast<std::size_t>(f)];
      occurrences_[static_cast<std::size_t>(slot++)] = static_cast<int>(i);
    }
  }
  queue_.reserve(task.facts.size());
}

void AxiomEvaluator::fact_became_true(std::span<Word> s, FactId f, int layer) {
  const auto fact = static_cast<std::size_t>(f);
  for (int k = occurrence_begin_[fact]; k < occurrence_begin_[fact + 1]; ++k) {
    const auto i = static_cast<std::size_t>(occurrences_[static_cast<std::size_t>(k)]);
    if (--remaining_[i] != 0) continue;
    const Axiom& a = task_.axioms[i];
    // Axioms of higher layers are fired when their layer starts.
    if (a.layer != layer || holds(s, a.head)) continue;
    set_fact(s, a.head);
    queue_.push_back(a.head);
  }
}

void AxiomEvaluator::evaluate(std::span<Word> s) {
  if (layers_.empty()) return;
  for (FactId f : derived_facts_) clear_fact(s, f);
  std::copy(body_size_.begin(), body_size_.end(), remaining_.begin());
  const auto num_facts = static_cast<FactId>(task_.facts.size());
  constexpr int kBasicFacts = -1;  // no axiom is of this layer: nothing fires yet
  for (std::size_t w = 0; w < s.size(); ++w) {
    for (Word bits = s[w]; bits != 0; bits &= bits - 1) {
      const auto f = static_cast<FactId>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits)));
      if (f < num_facts) fact_became_true(s, f, kBasicFacts);
    }
  }
  for (int l = 0; l < static_cast<int>(layers_.size()); ++l) {
    const Layer& layer = layers_[static_cast<std::size_t>(l)];
    queue_.clear();
    for (int i = layer.axioms_begin; i < layer.axioms_end; ++i) {
      const Axiom& a = task_.axioms[static_cast<std::size_t>(i)];
      if (remaining_[static_cast<std::size_t>(i)] == 0 && !holds(s, a.head)) {
        set_fact(s, a.head);
        queue_.push_back(a.head);
      }
    }
    while (!queue_.empty()) {
      const FactId f = queue_.back();
      queue_.pop_back();
      fact_became_true(s, f, l);
    }
    for (int i = layer.negations_begin; i < layer.negations_end; ++i) {
      const DerivedNegation& n = task_.derived_negations[static_cast<std::size_t>(i)];
      if (holds(s, n.positive)) continue;
      set_fact(s, n.negative);
      fact_became_true(s, n.negative, l);
    }
  }
}

}  // namespace tabula::planner
