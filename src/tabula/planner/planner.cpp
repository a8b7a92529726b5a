#include "tabula/planner/planner.hpp"

#include <chrono>
#include <memory>

#include "tabula/planner/grounding.hpp"
#include "tabula/planner/heuristic.hpp"
#include "tabula/planner/pruning.hpp"

namespace tabula::planner {
namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

PlannerResult plan(const Task& task, const PlannerOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<Heuristic> heuristic = make_heuristic(options.heuristic, task);
  std::unique_ptr<PruningMethod> pruning;
  if (options.safe_pruning) pruning = std::make_unique<SafePruning>(task);
  const SearchResult found = search(task, *heuristic, options.search, pruning.get());

  PlannerResult result;
  result.status = found.status;
  result.cost = found.cost;
  result.statistics = found.statistics;
  result.plan = plan_steps(task, found.plan);
  result.optimal = found.status == SearchStatus::Solved &&
                   options.search.algorithm == SearchAlgorithm::AStar && heuristic->is_admissible();
  result.uses_action_costs = task.uses_action_costs;
  result.num_facts = task.facts.size();
  result.num_operators = task.operators.size();
  result.timings.search_ms = milliseconds_since(start);
  return result;
}

PlannerResult plan(const pddl::Domain& domain, const pddl::Problem& problem,
                   const PlannerOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Task task = ground(domain, problem);
  const double ground_ms = milliseconds_since(start);
  PlannerResult result = plan(task, options);
  result.timings.ground_ms = ground_ms;
  return result;
}

}  // namespace tabula::planner
