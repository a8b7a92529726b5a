// tabula::scene — random cluttered scenes for tests and benchmarks.
//
// Boxes and cylinders of tabletop sizes, each graspable by the default gripper, resting on the
// table or (with stack_probability) on another object that supports them, without
// interpenetration, within a square of side 2·spread around the table centre. Deterministic:
// the same options give the same scene on every machine (std::mt19937_64 with explicit
// distributions implemented here, not the standard library's unspecified ones).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "tabula/scene/scene.hpp"

namespace tabula::scene {

/// The automatic spread: kAutoSpreadPerSqrtObject · √objects, at least kMinAutoSpread, so that
/// the objects cover about the same fraction of the square at any count (50 objects: 0.42 m).
inline constexpr double kAutoSpreadPerSqrtObject = 0.06;
inline constexpr double kMinAutoSpread = 0.15;

/// Where objects may stand, when not anywhere on the table (e.g. where the arm reaches; scene
/// does not know the arm: the caller says, see cli/reachable_region.hpp).
struct PlacementRegion {
  /// Whether an object whose footprint has this radius about its centre (x, y) (world, m) may
  /// stand there. Called for every candidate placement that is on the table and clear of others.
  std::function<bool(double x, double y, double radius)> contains;
  geometry::Vec2 centre = geometry::Vec2::Zero();  ///< of the placement square, world xy
  /// The region's bounding box, world xy: candidates are drawn in the square clipped to it.
  geometry::Vec2 min = geometry::Vec2::Zero();
  geometry::Vec2 max = geometry::Vec2::Zero();
  std::string description;  ///< for messages, e.g. "where the arm reaches"
};

struct GenerateOptions {
  int objects = 10;
  std::uint64_t seed = 1;
  double spread = 0;               ///< half side of the placement square, metres; 0: automatic
  double stack_probability = 0.1;  ///< chance that an object is placed on another one
  /// Unset (the default): the square is centred on the table and objects go anywhere on it —
  /// the scenes of earlier versions, bit for bit. Set: the square is centred on region->centre,
  /// clipped to its box, and every object's placement must satisfy region->contains.
  std::optional<PlacementRegion> region = std::nullopt;
};

/// The spread actually used: options.spread, or the automatic one when it is 0.
double effective_spread(const GenerateOptions& options);

/// Throws std::invalid_argument when the objects cannot be placed (too many for the spread).
Scene generate_scene(const GenerateOptions& options);

}  // namespace tabula::scene
