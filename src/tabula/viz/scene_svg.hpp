// tabula::viz — the top view of a scene as SVG: the table, every object's footprint with its
// PDDL name and id, the offered pushes (arrows as long as the push, labelled with their cost),
// the block relations (red dashed: blocks the grasp; blue dotted: blocks a push; the arrow
// points at the blocked object), stacks, the planned order (numbered steps), the robot's base (a
// marker with the model's name) and, given a reachability map, the outline of where the arm
// reaches (light green, dashed).
// The view: the objects' footprints and the base with a margin (the whole table when there are no
// objects), the table drawn where it is in view. World x points right, world y up;
// 1 m = pixels_per_metre pixels, times up to kMaxZoom when the view is smaller than the table.
// Labels (each object's name, id and steps; push costs) are placed greedily: the first of a ring
// of positions around the object that overlaps no label placed before (then with a thin line to
// the object); each label is a <g class="label" data-box="x y width height"> (its box in pixels,
// from the text's length), so that a reader can check that none overlap.
#pragma once

#include <string>
#include <string_view>

#include "tabula/clearing/scene_planner.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/reachability/workspace_map.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::viz {

/// The most a view smaller than the table is enlarged.
inline constexpr double kMaxZoom = 2.0;

struct SvgOptions {
  double pixels_per_metre = 800;
  bool show_pushes = true;
  bool show_blocks = true;
  /// Where the arm reaches (drawn as an outline), or nullptr (not drawn). Not owned.
  const reachability::WorkspaceMap* workspace = nullptr;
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
