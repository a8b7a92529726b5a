// Planning a scene through the library: read a scene file, compute the geometric facts, find
// the cheapest plan of pushes and grasps, print it with the scene's object ids.
//
//   plan_scene SCENE.json
#include <iostream>

#include "tabula/clearing/scene_planner.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/scene_io.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: plan_scene SCENE.json\n";
    return 2;
  }
  try {
    const tabula::scene::Scene scene = tabula::scene::read_scene_file(argv[1]);
    const tabula::predicates::SymbolicState facts = tabula::predicates::compute_predicates(scene);
    const tabula::clearing::ScenePlan plan = tabula::clearing::plan_scene(facts, {});
    if (plan.status != tabula::planner::SearchStatus::Solved) {
      std::cout << "no plan: " << tabula::planner::to_string(plan.status) << "\n";
      return 1;
    }
    for (const tabula::clearing::PlannedStep& step : plan.steps) {
      std::cout << step.action << " " << facts.objects[static_cast<std::size_t>(step.object)].id;
      if (step.direction >= 0) std::cout << " along dir" << step.direction + 1;
      std::cout << " (cost " << step.cost << ")\n";
    }
    std::cout << "total cost " << plan.cost << "\n";
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
