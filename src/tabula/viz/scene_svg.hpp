// tabula::viz — the top view of a scene as SVG: the table, every object's footprint with its
// PDDL name and id, the offered pushes (arrows as long as the push, labelled with their cost),
// the block relations (red dashed: blocks the grasp; blue dotted: blocks a push; the arrow
// points at the blocked object), stacks, and the planned order (numbered steps).
// World x points right, world y up; 1 m = pixels_per_metre pixels.
#pragma once

#include <string>

#include "tabula/clearing/scene_planner.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::viz {

struct SvgOptions {
  double pixels_per_metre = 800;
  bool show_pushes = true;
  bool show_blocks = true;
};

/// `plan` may be null (no order drawn).
std::string scene_svg(const scene::Scene& scene, const predicates::SymbolicState& state,
                      const clearing::ScenePlan* plan, const SvgOptions& options = {});

}  // namespace tabula::viz
