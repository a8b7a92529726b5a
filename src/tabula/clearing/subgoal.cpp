#include "tabula/clearing/subgoal.hpp"

#include <algorithm>

namespace tabula::clearing {

std::vector<PlannedStep> free_grasps(const predicates::SymbolicState& state,
                                     const ReachabilityFacts& facts,
                                     const std::vector<int>& goal) {
  const bool several = state.actions.several_grasps();
  std::vector<int> objects = goal;
  std::sort(objects.begin(), objects.end());
  std::vector<PlannedStep> steps;
  for (const int o : objects) {
    const bool loaded = std::any_of(state.on.begin(), state.on.end(),
                                    [o](const std::pair<int, int>& p) { return p.second == o; });
    if (loaded) continue;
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

}  // namespace tabula::clearing
