// tabula::planner — the one-call planner: PDDL text or AST in, plan and statistics out.
//
// This is what `tabula solve` and the clearing loop call. Expected outcomes (no plan, out of time
// or memory, in grounding or search) are values in PlannerResult::status; malformed or unsupported
// input throws pddl::ParseError or GroundingError, a heuristic that refuses the task throws
// UnsupportedTask (unless the fallback of PlannerOptions replaces it).
#pragma once

#include <string>
#include <vector>

#include "tabula/pddl/ast.hpp"
#include "tabula/planner/plan.hpp"
#include "tabula/planner/search.hpp"
#include "tabula/planner/task.hpp"

namespace tabula::planner {

struct PlannerOptions {
  SearchOptions search;
  std::string heuristic = "lmcut";  ///< blind | hmax | lmcut | ff
  /// When `heuristic` refuses the task (UnsupportedTask: lmcut with conditional effects), search
  /// with the first of kFallbackHeuristics that accepts it instead of throwing; the result names
  /// the heuristic used and why (PlannerResult::heuristic, ::fallback_reason). The answer stays
  /// optimal with A*: every fallback is admissible. Off: an explicit choice that refuses throws.
  bool heuristic_fallback = true;
  /// Safe pruning (see pruning.hpp): commit to required actions that cannot hurt, skip actions
  /// that make nothing new true. Off only to measure what it saves.
  bool safe_pruning = true;
};

/// The fallbacks, in order: admissible, and each handles every task the one before handles
/// (hmax handles conditional effects; blind handles everything).
inline constexpr const char* kFallbackHeuristics[] = {"hmax", "blind"};

struct PlannerTimings {
  double parse_ms = 0;
  double ground_ms = 0;
  double search_ms = 0;
};

struct PlannerResult {
  SearchStatus status = SearchStatus::Unsolvable;
  std::vector<PlanStep> plan;  ///< user-visible steps (artificial operators removed)
  Cost cost = 0;
  SearchStatistics statistics;
  PlannerTimings timings;
  bool optimal = false;       ///< solved by A* with an admissible heuristic
  bool uses_action_costs = false;
  /// The heuristic the search used (options.heuristic unless it fell back); empty when grounding
  /// stopped before a heuristic was made.
  std::string heuristic;
  /// Why the search did not use options.heuristic, one line for people ("lmcut does not handle
  /// conditional effects; using hmax (admissible)"); empty without a fallback.
  std::string fallback_reason;
  std::size_t num_facts = 0;
  std::size_t num_operators = 0;
  /// The status OutOfTime or OutOfMemory was reached while grounding, before any search (the
  /// plan, statistics and sizes are then empty).
  bool stopped_in_grounding = false;
};

/// Grounds and searches. The time and memory limits of options.search hold for grounding too:
/// the time limit counts from this call (the search gets what grounding left), the memory limit
/// applies to the grounder's data, then to the search's. timings.parse_ms is left 0 (the caller
/// parsed).
PlannerResult plan(const pddl::Domain& domain, const pddl::Problem& problem,
                   const PlannerOptions& options = {});

/// Searches an already grounded task.
PlannerResult plan(const Task& task, const PlannerOptions& options = {});

}  // namespace tabula::planner
