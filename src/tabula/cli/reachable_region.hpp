// The generator limited to where the arm reaches (`tabula generate --region reachable`, the
// default, and `tabula bench clear`): scene::PlacementRegion from a reachability::WorkspaceMap;
// and the reach notes of a loaded scene (plan, clear).
#pragma once

#include <cstddef>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tabula/reachability/workspace_map.hpp"
#include "tabula/scene/generate.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::cli {

/// The share of an object's footprint radius (about its centre) that must lie in the reachable
/// region, every 45° (WorkspaceMap::reachable_disc): the centre, where the paper's grasp holds
/// it, and the middle of the object, where grasps along its long side do; the whole radius
/// would cost the region's outer 5–7 cm for little more.
inline constexpr double kReachableShareOfRadius = 0.5;

/// Objects only where `map` says a top-down grasp reaches: the square centred on the centroid
/// of the reachable cells, clipped to their bounding box. A map without a reachable cell gives a
/// region that holds nothing (generate then says there is no room where the arm reaches).
scene::PlacementRegion reachable_region(std::shared_ptr<const reachability::WorkspaceMap> map);

/// Steps by which the automatic spread grows (m).
inline constexpr double kSpreadStep = 0.01;

/// The area (m²) of the reachable cells whose centres lie within `spread` of `centre` (max norm).
double reachable_area_within(const reachability::WorkspaceMap& map, const geometry::Vec2& centre,
                             double spread);

/// `options` with `region` set to where the generator's robot (scene::generate_scene's: the
/// WAM of the bundled scenes) reaches over the generator's table, from the cached map
/// (reachability::cached_workspace_map: built once, then read from ~/.cache/tabula). An
/// automatic spread (0) becomes the least (in kSpreadStep) whose square holds as much reachable
/// area as the automatic square holds table on the whole table, so that objects are as dense as
/// with --region table (at most the whole region: 50 objects fill it for the WAM). Throws
/// kinematics::RobotModelError when the robot model cannot be read.
scene::GenerateOptions reachable_generate_options(scene::GenerateOptions options);

/// An object whose centre the scene's arm cannot reach with a top-down grasp.
struct OutOfReach {
  std::string id;
  double x = 0, y = 0;  ///< world, m
  /// "box3 at (0.92, 0.10) is outside the arm's reach" (the id as clearing::id_for_comment
  /// writes it: quoted when it holds anything unusual).
  std::string note() const;
};

/// A loaded scene's reachability: the map of its robot, base and table, and its objects out of
/// reach.
struct SceneReach {
  std::shared_ptr<const reachability::WorkspaceMap> map;  ///< null when the robot is unreadable
  std::vector<OutOfReach> objects;  ///< whose centre (world xy) the map says is not reachable
};

/// The map (cached) and the objects whose centre it says is not reachable. Scene loading notes
/// them and goes on (Algorithm 1 decides what the arm can do); no map and no objects when the
/// robot model cannot be read (the command reports that itself).
SceneReach scene_reach(const scene::Scene& scene);

/// Notes on stderr beyond this many are summed up in one line (--json lists every object).
inline constexpr std::size_t kMaxReachNotes = 20;

/// "note: box3 at (0.92, 0.10) is outside the arm's reach", one line per object (at most
/// kMaxReachNotes, then "note: and N more objects are outside the arm's reach").
void print_reach_notes(std::ostream& err, const SceneReach& reach);

/// The --json form: [{"id", "xy": [x, y]}, ...].
nlohmann::json out_of_reach_json(const SceneReach& reach);

}  // namespace tabula::cli
