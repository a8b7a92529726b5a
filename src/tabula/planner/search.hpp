// tabula::planner — best-first search over the grounded task.
//
// One engine, three orderings of the open list by (key, h, generation order):
//   A*                key = g + h      (optimal with an admissible heuristic; reopens closed nodes
//                                      reached again more cheaply, so inconsistent h is fine)
//   weighted A*       key = g + W·h    (W an integer ≥ 1, as in Fast Downward)
//   greedy best-first key = h
// Ties: lower key first, then lower h, then the node generated first (FIFO). Successors are
// generated in operator-id order, so the same task and options give the same plan.
// Duplicate detection on the full bit-packed state. Dead ends (h = kDeadEnd) are dropped.
//
// Limits: the wall-clock limit is checked at every expansion and after every evaluation, and the
// heuristic gets it as its deadline (lmcut abandons an evaluation that passes it, on huge tasks
// where one evaluation takes a second); the memory limit counts the bytes
// the search itself allocates (states, node records, open list, hash table), since the kernel
// would kill rather than report.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "tabula/planner/heuristic.hpp"
#include "tabula/planner/task.hpp"

namespace tabula::planner {

class PruningMethod;

enum class SearchAlgorithm { AStar, WeightedAStar, GreedyBestFirst };

/// SearchOptions::cost_bound's "no bound".
inline constexpr Cost kNoCostBound = std::numeric_limits<Cost>::max();

/// What the search reports as it goes: each time the key of the expanded nodes rises (a new
/// f-layer in A*) or, in greedy search, a lower h than ever is reached.
struct SearchProgress {
  Cost key = 0;
  Cost h = 0;
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  double elapsed_s = 0;
};

struct SearchOptions {
  SearchAlgorithm algorithm = SearchAlgorithm::AStar;
  int weight = 1;  ///< W for weighted A* (ignored otherwise)
  double time_limit_s = std::numeric_limits<double>::infinity();
  std::uint64_t memory_limit_mb = 4096;
  /// Only plans cheaper than this are looked for: a node with g + h ≥ cost_bound (unweighted,
  /// whatever the algorithm) is registered and evaluated but never opened. With an admissible
  /// heuristic that loses no plan cheaper than the bound; a search that finds none reports
  /// Unsolvable ("none cheaper"). A* with cost_bound > the optimal cost expands exactly the nodes
  /// it expands without a bound, in the same order (it never pops a node of f above the optimal
  /// cost), so it finds the same plan. kNoCostBound: no bound.
  Cost cost_bound = kNoCostBound;
  /// Called on progress (see SearchProgress); may be empty. Keep it cheap.
  std::function<void(const SearchProgress&)> progress;
};

enum class SearchStatus { Solved, Unsolvable, OutOfTime, OutOfMemory };

const char* to_string(SearchStatus status);

struct SearchStatistics {
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  std::uint64_t evaluated = 0;   ///< heuristic evaluations
  std::uint64_t reopened = 0;
  std::uint64_t dead_ends = 0;
  std::uint64_t pruned = 0;      ///< applicable operators removed by the pruning method
  std::uint64_t bound_pruned = 0;  ///< nodes not opened for SearchOptions::cost_bound
  std::uint64_t peak_memory_bytes = 0;
  Cost initial_h = 0;
};

struct SearchResult {
  SearchStatus status = SearchStatus::Unsolvable;
  std::vector<OperatorId> plan;  ///< includes artificial operators; the caller filters them
  Cost cost = 0;
  SearchStatistics statistics;
};

/// Runs the search. `pruning` may be null. Unsolvable means the (pruned) state space was exhausted;
/// the pruning methods shipped here are safe, so it is then proven unsolvable.
SearchResult search(const Task& task, Heuristic& heuristic, const SearchOptions& options,
                    PruningMethod* pruning = nullptr);

}  // namespace tabula::planner
