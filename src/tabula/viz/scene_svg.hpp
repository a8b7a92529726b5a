// tabula::viz — the top view of a scene as SVG: the table, every object's footprint with its
// PDDL name and id, the offered pushes (arrows as long as the push, labelled with their cost),
// the block relations (red dashed: blocks the grasp; blue dotted: blocks a push; the arrow
// points at the blocked object), stacks, and the planned order (numbered steps).
// World x points right, world y up; 1 m = pixels_per_metre pixels.
#pragma once

#include <string>
#include <string_view>

#include "tabula/clearing/scene_planner.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::viz {

struct SvgOptions {
  double pixels_per_metre = 800;
  bool show_pushes = true;
  bool show_blocks = true;
};

/// text as XML character data or an attribute value (either quote): & < > " ' as entities;
/// invalid UTF-8 bytes and the characters XML 1.0 forbids (controls other than tab, newline,
/// carriage return; U+FFFE, U+FFFF) each become U+FFFD. Every text and attribute value of
/// scene_svg goes through it, so no id can break the file or inject markup.
std::string xml_escape(std::string_view text);

/// `plan` may be null (no order drawn).
std::string scene_svg(const scene::Scene& scene, const predicates::SymbolicState& state,
                      const clearing::ScenePlan* plan, const SvgOptions& options = {});

}  // namespace tabula::viz
