#include "tabula/planner/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <system_error>
#include <thread>
#include <unordered_map>
#include <utility>

#include "tabula/planner/axioms.hpp"
#include "tabula/planner/grounding.hpp"
#include "tabula/planner/heuristic.hpp"
#include "tabula/planner/pruning.hpp"
#include "tabula/planner/reusable_grounder.hpp"
#include "tabula/planner/state.hpp"
#include "tabula/planner/stubborn_sets.hpp"

namespace tabula::planner {
namespace {

constexpr double kMillisecondsPerSecond = 1000.0;
constexpr int kMebibyteShift = 20;  // 1 MiB = 2^20 bytes
constexpr OperatorId kNoOperatorId = -1;

/// Megabytes (MiB) as bytes, saturating (as the search counts its limit).
std::uint64_t memory_limit_bytes(std::uint64_t megabytes) {
  const std::uint64_t max_megabytes = std::numeric_limits<std::uint64_t>::max() >> kMebibyteShift;
  return megabytes > max_megabytes ? std::numeric_limits<std::uint64_t>::max()
                                   : megabytes << kMebibyteShift;
}

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

/// A task of a run stopped at a limit is freed on a detached thread: a huge one (agricola-sat18:
/// 250,000 operators, a million heap blocks) takes a good part of a second to free, more than
/// the slack the limits promise (as grounding.cpp does with a stopped grounding).
void free_detached(Task&& task) {
  try {
    std::thread([doomed = std::move(task)]() mutable { doomed = Task(); }).detach();
  } catch (const std::system_error&) {
    // No thread to be had: the task was freed here, with the callable that held it.
  }
}

/// The result of a run stopped at the time limit in `stage`, before any search.
PlannerResult stopped_out_of_time(PlannerStage stage, const Task& task,
                                  std::chrono::steady_clock::time_point start) {
  PlannerResult result;
  result.status = SearchStatus::OutOfTime;
  result.stopped_in = stage;
  result.uses_action_costs = task.uses_action_costs;
  result.num_facts = task.facts.size();
  result.num_operators = task.operators.size();
  result.timings.search_ms = milliseconds_since(start);
  return result;
}

/// The operator name of a step: "push o1 dir2".
std::string operator_name(const PlanStep& step) {
  std::string name = step.action;
  for (const std::string& arg : step.args) name += " " + arg;
  return name;
}

/// `result` becomes the incumbent's plan (checked: `operators`, of cost `cost`).
void take_incumbent(PlannerResult& result, const Task& task,
                    const std::vector<OperatorId>& operators, Cost cost, IncumbentUse use) {
  result.status = SearchStatus::Solved;
  result.plan = plan_steps(task, operators);
  result.cost = cost;
  result.incumbent = use;
}

}  // namespace

const char* to_string(IncumbentUse use) {
  switch (use) {
    case IncumbentUse::None: return "none";
    case IncumbentUse::Rejected: return "rejected";
    case IncumbentUse::Bounded: return "bounded";
    case IncumbentUse::Proven: return "proven";
    case IncumbentUse::Returned: return "returned";
  }
  return "unknown";
}

std::optional<Cost> check_incumbent(const Task& task, const std::vector<PlanStep>& steps,
                                    std::vector<OperatorId>* operators) {
  // The operators of the steps, found in one pass over the task (the first of a name).
  std::unordered_map<std::string, OperatorId> wanted;
  for (const PlanStep& step : steps) wanted.emplace(operator_name(step), kNoOperatorId);
  std::size_t found = 0;
  for (std::size_t i = 0; i < task.operators.size() && found < wanted.size(); ++i) {
    const auto it = wanted.find(task.operators[i].name);
    if (it != wanted.end() && it->second == kNoOperatorId && !task.operators[i].artificial) {
      it->second = static_cast<OperatorId>(i);
      ++found;
    }
  }
  std::vector<OperatorId> ids;
  AxiomEvaluator axioms(task);
  PackedState s = initial_state(task);
  PackedState next(s.size());
  Cost cost = 0;
  const auto step_by = [&](OperatorId id) {
    const Operator& op = task.operators[static_cast<std::size_t>(id)];
    apply(op, s, next);
    if (axioms.active()) axioms.evaluate(next);
    s.swap(next);
    ids.push_back(id);
    cost += op.cost;  // at most steps × kMaxActionCost: no overflow (task.hpp)
  };
  // A step with no applicable operator of its name: the cheapest applicable one (the first of
  // them) of the same action on the same first argument, e.g. another grasp candidate.
  const auto substitute = [&](const PlanStep& step) {
    const std::string prefix = step.action + (step.args.empty() ? "" : " " + step.args.front());
    OperatorId best = kNoOperatorId;
    for (std::size_t i = 0; i < task.operators.size(); ++i) {
      const Operator& op = task.operators[i];
      const bool same = op.name.size() > prefix.size() &&
                        op.name.compare(0, prefix.size(), prefix) == 0 &&
                        op.name[prefix.size()] == ' ';
      if (same && !op.artificial && is_applicable(op, s) &&
          (best == kNoOperatorId || op.cost < task.operators[static_cast<std::size_t>(best)].cost)) {
        best = static_cast<OperatorId>(i);
      }
    }
    return best;
  };
  for (const PlanStep& step : steps) {
    OperatorId id = wanted.at(operator_name(step));
    if (id == kNoOperatorId || !is_applicable(task.operators[static_cast<std::size_t>(id)], s)) {
      id = substitute(step);
    }
    if (id == kNoOperatorId) return std::nullopt;
    step_by(id);
  }
  // A disjunctive goal is reached through artificial achievers (free, not shown in plans): each
  // applicable one that changes the state, until the goal holds or none is left.
  for (std::size_t i = 0; i < task.operators.size() && !is_goal(task, s); ++i) {
    const Operator& op = task.operators[i];
    if (!op.artificial || !is_applicable(op, s)) continue;
    apply(op, s, next);
    if (axioms.active()) axioms.evaluate(next);
    if (next != s) step_by(static_cast<OperatorId>(i));
  }
  if (!is_goal(task, s)) return std::nullopt;
  if (operators != nullptr) *operators = std::move(ids);
  return cost;
}

const char* to_string(PlannerStage stage) {
  switch (stage) {
    case PlannerStage::Grounding: return "grounding";
    case PlannerStage::Setup: return "building the heuristic";
    case PlannerStage::Search: return "searching";
  }
  return "unknown";
}

namespace {

PlannerResult plan_task(const Task& task, const PlannerOptions& options,
                        const std::optional<Cost>& bound, bool* optimal_search = nullptr);

}  // namespace

PlannerResult plan(const Task& task, const PlannerOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.incumbent.empty()) return plan_task(task, options, std::nullopt);
  std::vector<OperatorId> operators;
  const std::optional<Cost> cost = check_incumbent(task, options.incumbent, &operators);
  // The time limit counts from this call: checking the incumbent took some of it.
  PlannerOptions rest = options;
  if (rest.search.time_limit_s >= 0) {
    rest.search.time_limit_s = std::max(
        0.0, options.search.time_limit_s - milliseconds_since(start) / kMillisecondsPerSecond);
  }
  if (!cost) {
    PlannerResult result = plan_task(task, rest, std::nullopt);
    result.incumbent = IncumbentUse::Rejected;
    return result;
  }
  PlannerResult result;
  bool optimal_search = false;
  if (options.incumbent_first) {
    result.uses_action_costs = task.uses_action_costs;
    result.num_facts = task.facts.size();
    result.num_operators = task.operators.size();
    result.heuristic = options.heuristic;
    result.status = SearchStatus::OutOfTime;  // not searched: taken as below
  } else {
    // Plans of cost ≤ U, or (ties pruned) < U: nothing cheaper is lost either way.
    result = plan_task(task, rest, options.prune_incumbent_ties ? *cost : *cost + 1,
                       &optimal_search);
  }
  result.incumbent_cost = *cost;
  if (result.status == SearchStatus::Solved) {
    result.incumbent = IncumbentUse::Bounded;
  } else if (result.status == SearchStatus::Unsolvable) {
    // No plan cheaper than the bound: the incumbent is optimal (when the search is optimal).
    take_incumbent(result, task, operators, *cost, IncumbentUse::Proven);
    result.optimal = optimal_search;
  } else {
    take_incumbent(result, task, operators, *cost, IncumbentUse::Returned);
    result.optimal = false;
  }
  result.timings.search_ms = milliseconds_since(start);
  return result;
}

namespace {

/// plan(task, options) without an incumbent; `bound`: SearchOptions::cost_bound.
PlannerResult plan_task(const Task& task, const PlannerOptions& options,
                        const std::optional<Cost>& bound, bool* optimal_search) {
  const auto start = std::chrono::steady_clock::now();
  const double time_limit_s = options.search.time_limit_s;
  // NaN and negative limits are left to search(), which refuses them (std::invalid_argument).
  const bool limited = time_limit_s >= 0;
  const auto out_of_time = [&] {
    return limited && milliseconds_since(start) / kMillisecondsPerSecond >= time_limit_s;
  };
  if (out_of_time()) {
    return stopped_out_of_time(PlannerStage::Setup, task, start);
  }
  std::unique_ptr<Heuristic> heuristic;
  std::string fallback_reason;
  try {
    heuristic = make_heuristic(options.heuristic, task);
  } catch (const UnsupportedTask& e) {
    if (options.fallback_heuristic.empty()) throw;
    heuristic = make_heuristic(options.fallback_heuristic, task);
    fallback_reason = e.construct().empty() ? e.what() : e.construct();
  }
  std::unique_ptr<PruningMethod> pruning;
  if (options.safe_pruning || options.stubborn_sets) {
    pruning = std::make_unique<SafeAndStubbornPruning>(task, options.safe_pruning,
                                                       options.stubborn_sets);
  }
  if (out_of_time()) {
    return stopped_out_of_time(PlannerStage::Setup, task, start);
  }
  // The search gets what the set-up left of the time limit.
  SearchOptions search_options = options.search;
  if (bound) search_options.cost_bound = *bound;
  if (limited) {
    search_options.time_limit_s =
        std::max(0.0, time_limit_s - milliseconds_since(start) / kMillisecondsPerSecond);
  }
  const SearchResult found = search(task, *heuristic, search_options, pruning.get());

  PlannerResult result;
  result.status = found.status;
  result.cost = found.cost;
  result.statistics = found.statistics;
  result.plan = plan_steps(task, found.plan);
  result.optimal = found.status == SearchStatus::Solved &&
                   options.search.algorithm == SearchAlgorithm::AStar && heuristic->is_admissible();
  result.heuristic = std::string(heuristic->name());
  result.fallback_reason = fallback_reason;
  result.uses_action_costs = task.uses_action_costs;
  result.num_facts = task.facts.size();
  result.num_operators = task.operators.size();
  if (optimal_search != nullptr) {
    *optimal_search = options.search.algorithm == SearchAlgorithm::AStar && heuristic->is_admissible();
  }
  result.timings.search_ms = milliseconds_since(start);
  return result;
}

/// Grounds with `ground_task(GroundingOptions)` under the limits of options.search, then
/// searches with what is left of the time.
template <typename GroundTask>
PlannerResult ground_and_plan(const GroundTask& ground_task, const PlannerOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  GroundingOptions grounding;
  grounding.memory_limit_bytes = memory_limit_bytes(options.search.memory_limit_mb);
  const std::chrono::duration<double> time_limit(options.search.time_limit_s);
  // A limit too large for the clock (or infinite) leaves the default: no deadline.
  if (time_limit < std::chrono::steady_clock::time_point::max() - start) {
    grounding.deadline =
        start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(time_limit);
  }
  std::optional<Task> task;
  try {
    task.emplace(ground_task(grounding));
  } catch (const GroundingLimitExceeded& e) {
    PlannerResult result;
    result.status = e.limit() == GroundingLimitExceeded::Limit::Time ? SearchStatus::OutOfTime
                                                                     : SearchStatus::OutOfMemory;
    result.stopped_in_grounding = true;
    result.stopped_in = PlannerStage::Grounding;
    result.timings.ground_ms = milliseconds_since(start);
    return result;
  }
  const double ground_ms = milliseconds_since(start);
  // The time limit covers grounding and search together.
  PlannerOptions search_options = options;
  search_options.search.time_limit_s =
      std::max(0.0, options.search.time_limit_s - ground_ms / kMillisecondsPerSecond);
  PlannerResult result = plan(*task, search_options);
  result.timings.ground_ms = ground_ms;
  if (result.status == SearchStatus::OutOfTime || result.status == SearchStatus::OutOfMemory) {
    free_detached(std::move(*task));
  }
  return result;
}

}  // namespace

PlannerResult plan(const pddl::Domain& domain, const pddl::Problem& problem,
                   const PlannerOptions& options) {
  return ground_and_plan(
      [&](const GroundingOptions& grounding) { return ground(domain, problem, grounding); },
      options);
}

PlannerResult plan(ReusableGrounder& grounder, const pddl::Problem& problem,
                   const PlannerOptions& options) {
  return ground_and_plan(
      [&](const GroundingOptions& grounding) { return grounder.ground(problem, grounding); },
      options);
}

}  // namespace tabula::planner
