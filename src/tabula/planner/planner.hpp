// tabula::planner — the one-call planner: PDDL text or AST in, plan and statistics out.
//
// This is what `tabula solve` and the clearing loop call. Expected outcomes (no plan, out of time
// or memory, in grounding or search) are values in PlannerResult::status; malformed or unsupported
// input throws pddl::ParseError or GroundingError, a heuristic that refuses the task throws
// UnsupportedTask.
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
  /// When `heuristic` refuses the task (UnsupportedTask), this one is used instead (empty: the
  /// refusal is thrown). PlannerResult::heuristic and fallback_reason say what happened.
  std::string fallback_heuristic;
  /// Safe pruning (see pruning.hpp): commit to required actions that cannot hurt, skip actions
  /// that make nothing new true. Off only to measure what it saves.
  bool safe_pruning = true;
  /// Strong stubborn sets (stubborn_sets.hpp), combined with the safe pruning (commitment
  /// first, then stubborn sets, then useless operators): expand only operators that no
  /// reordering of a plan can do without. Keeps A* optimal. Off by default here so that the
  /// clearing loop keeps its plans (ties between optimal plans fall differently); `tabula solve`
  /// turns it on (--pruning all).
  bool stubborn_sets = false;
};

/// Where a run stopped at a limit: grounding, building the heuristic and the pruning method
/// (linear in the task, but a fraction of a second on tasks of 250,000 operators), or searching
/// (which includes evaluating the heuristic).
enum class PlannerStage { Grounding, Setup, Search };

/// "grounding", "building the heuristic", "searching": for "out of time while …".
const char* to_string(PlannerStage stage);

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
  std::string heuristic;      ///< the heuristic the search used
  /// Set when PlannerOptions::heuristic refused the task and the fallback was used: the construct
  /// it refused ("derived predicates", "conditional effects").
  std::string fallback_reason;
  bool uses_action_costs = false;
  std::size_t num_facts = 0;
  std::size_t num_operators = 0;
  /// The status OutOfTime or OutOfMemory was reached while grounding, before any search (the
  /// plan, statistics and sizes are then empty).
  bool stopped_in_grounding = false;
  /// With status OutOfTime or OutOfMemory: the stage that reached the limit (Grounding exactly
  /// when stopped_in_grounding; Setup leaves the statistics empty too).
  PlannerStage stopped_in = PlannerStage::Search;
};

/// Grounds and searches. The time and memory limits of options.search hold for grounding too:
/// the time limit counts from this call (the search gets what grounding left), the memory limit
/// applies to the grounder's data, then to the search's. timings.parse_ms is left 0 (the caller
/// parsed).
PlannerResult plan(const pddl::Domain& domain, const pddl::Problem& problem,
                   const PlannerOptions& options = {});

class ReusableGrounder;

/// plan(domain, problem, options), grounding through `grounder` (reusable_grounder.hpp): the
/// same result; the exploration is kept for the next problem of a series that differs in
/// little (the clearing loop's replans).
PlannerResult plan(ReusableGrounder& grounder, const pddl::Problem& problem,
                   const PlannerOptions& options = {});

/// Searches an already grounded task. options.search.time_limit_s counts from this call: building
/// the heuristic and the pruning method is checked against it before and after (status
/// OutOfTime, stopped_in Setup), and the search gets what is left.
PlannerResult plan(const Task& task, const PlannerOptions& options = {});

}  // namespace tabula::planner
