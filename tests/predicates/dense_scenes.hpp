// Test helpers: dense clutter not made by `generate` (issue 8), shared by the predicate and
// clearing tests.
// - touching_row(): kRowBoxes boxes packed face to face, narrow sides together, in the WAM's
//   reach: every grasp candidate of every box is blocked by a neighbour.
// - seed123_cluster(): four objects a few centimetres apart, from the generated table of seed
//   123 (10 objects) as it was when the extended model without pulls gave up; poses in metres
//   and radians.
#pragma once

#include <string>

#include "predicates/scene_builders.hpp"

namespace tabula::predicates::testing {

// The row: boxes 9 cm along x (towards the robot), 6 cm along y (they fit the gripper across y),
// 8 cm high, touching along y, at world x 0.50.
inline constexpr int kRowBoxes = 5;
inline constexpr double kRowBoxAlongX = 0.09;
inline constexpr double kRowBoxAlongY = 0.06;
inline constexpr double kRowBoxHeight = 0.08;
inline constexpr double kRowX = 0.50;

inline scene::Scene touching_row() {
  scene::Scene scene = with_wam(empty_table());
  for (int c = 0; c < kRowBoxes; ++c) {
    add_box(scene, "c" + std::to_string(c), {kRowBoxAlongX, kRowBoxAlongY, kRowBoxHeight}, kRowX,
            (c - (kRowBoxes - 1) / 2.0) * kRowBoxAlongY);
  }
  return scene;
}

/// box7's width (its longer footprint side) in seed 123's table.
inline constexpr double kSeed123Box7Width = 0.1137242;

/// The cluster, with box7 `box7_width` wide (seed 123's by default).
inline scene::Scene seed123_cluster(double box7_width = kSeed123Box7Width) {
  scene::Scene scene = with_wam(empty_table());
  add_cylinder(scene, "cyl3", 0.0206054, 0.0874891, 0.5164022, -0.0556314, 0.7252435);
  add_box(scene, "box4", {0.0505360, 0.1109242, 0.1116695}, 0.6039691, -0.0678317, 0.7256510);
  add_box(scene, "box5", {0.0674201, 0.0798053, 0.1470344}, 0.5979957, -0.1628255, 2.5325186);
  add_box(scene, "box7", {0.0666096, box7_width, 0.1475563}, 0.5034317, -0.1642623, 2.8357626);
  return scene;
}

}  // namespace tabula::predicates::testing
