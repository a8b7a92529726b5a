// tabula::scene — random cluttered scenes for tests and benchmarks.
//
// Boxes and cylinders of tabletop sizes, each graspable by the default gripper, resting on the
// table or (with stack_probability) on another object that supports them, without
// interpenetration, within a square of side 2·spread around the table centre. Deterministic:
// the same options give the same scene on every machine (std::mt19937_64 with explicit
// distributions implemented here, not the standard library's unspecified ones).
#pragma once

#include <cstdint>

#include "tabula/scene/scene.hpp"

namespace tabula::scene {

struct GenerateOptions {
  int objects = 10;
  std::uint64_t seed = 1;
  double spread = 0.25;            ///< half side of the placement square, metres
  double stack_probability = 0.1;  ///< chance that an object is placed on another one
};

/// Throws std::invalid_argument when the objects cannot be placed (too many for the spread).
Scene generate_scene(const GenerateOptions& options);

}  // namespace tabula::scene
