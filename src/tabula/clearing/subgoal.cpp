#include "tabula/clearing/subgoal.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace tabula::clearing {
namespace {

int loads_of(const predicates::SymbolicState& state, int o) {
  return static_cast<int>(std::count_if(state.on.begin(), state.on.end(),
                                        [o](const std::pair<int, int>& p) { return p.second == o; }));
}

}  // namespace

std::vector<PlannedStep> free_grasps(const predicates::SymbolicState& state,
                                     const ReachabilityFacts& facts,
                                     const std::vector<int>& goal) {
  const bool several = state.actions.several_grasps();
  std::vector<int> objects = goal;
  std::sort(objects.begin(), objects.end());
  std::vector<PlannedStep> steps;
  for (const int o : objects) {
    if (loads_of(state, o) > 0) continue;
    const int candidates = several ? state.grasp_candidates(o) : 1;
    for (int g = 0; g < candidates; ++g) {
      const predicates::GraspOption& grasp = state.grasp_candidate(o, g);
      if (!grasp.graspable || !grasp.blockers.empty()) continue;
      if (facts.grasp_unreachable(o, g, several)) continue;
      PlannedStep step;
      step.action = "grasp";
      step.object = o;
      step.grasp = several ? g : -1;
      step.cost = 1;
      steps.push_back(step);
      break;
    }
  }
  return steps;
}

std::vector<int> nearest_to_free(const predicates::SymbolicState& state,
                                 const ReachabilityFacts& facts, const std::vector<int>& goal) {
  const bool several = state.actions.several_grasps();
  std::vector<std::pair<std::size_t, int>> order;  // (objects in the way, object)
  for (const int o : goal) {
    std::size_t fewest = std::numeric_limits<std::size_t>::max();
    const int candidates = several ? state.grasp_candidates(o) : 1;
    for (int g = 0; g < candidates; ++g) {
      const predicates::GraspOption& grasp = state.grasp_candidate(o, g);
      if (!grasp.graspable || facts.grasp_unreachable(o, g, several)) continue;
      fewest = std::min(fewest, grasp.blockers.size());
    }
    if (fewest == std::numeric_limits<std::size_t>::max()) continue;
    order.emplace_back(fewest + static_cast<std::size_t>(loads_of(state, o)), o);
  }
  std::sort(order.begin(), order.end());
  std::vector<int> objects;
  for (const auto& [in_the_way, o] : order) objects.push_back(o);
  return objects;
}

}  // namespace tabula::clearing
