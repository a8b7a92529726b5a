// Test support: a scene of many equal boxes on a grid, far enough apart that each object is its
// own independent group (no grasp or push of one consults another), as JSON text.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

namespace tabula::test {

/// Box edge and spacing (metres): 0.05 m cubes 0.5 m apart, far beyond the open gripper's
/// reach (0.16 m wide with a 0.02 m clearance) and the shortest push's sweep.
inline constexpr double kSpacedBoxSize = 0.05;
inline constexpr double kSpacedBoxPitch = 0.5;
/// The table's top height, metres (its pose is the top face's centre).
inline constexpr double kSpacedTableTop = 0.74;

/// `count` boxes with ids "box<i>", in rows of ⌈√count⌉, centred on a square table just large
/// enough (plus a metre of margin) to hold them.
inline std::string spaced_boxes_scene(int count) {
  const int per_row = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  const double side = per_row * kSpacedBoxPitch + 1.0;
  std::ostringstream out;
  out.precision(17);
  out << "{\"format\": \"tabula-scene/1\",\n"
      << " \"table\": {\"pose\": {\"xyz\": [0, 0, " << kSpacedTableTop
      << "], \"rpy\": [0, 0, 0]}, \"size\": [" << side << ", " << side << "]},\n"
      << " \"objects\": [\n";
  for (int i = 0; i < count; ++i) {
    const double x = (i % per_row - (per_row - 1) / 2.0) * kSpacedBoxPitch;
    const double y = (i / per_row - (per_row - 1) / 2.0) * kSpacedBoxPitch;
    out << (i == 0 ? "" : ",\n") << "  {\"id\": \"box" << i << "\", \"shape\": \"box\", \"size\": ["
        << kSpacedBoxSize << ", " << kSpacedBoxSize << ", " << kSpacedBoxSize
        << "], \"pose\": {\"xyz\": [" << x << ", " << y << ", "
        << kSpacedTableTop + kSpacedBoxSize / 2 << "], \"rpy\": [0, 0, 0]}}";
  }
  out << "\n ],\n \"robot\": {\"model\": \"wam\", \"base\": {\"xyz\": [0, 0, 1.071], \"rpy\": [0, 0, 0]}},\n"
      << " \"gripper\": {\"preset\": \"default\"}\n}\n";
  return out.str();
}

}  // namespace tabula::test
