// Small scene texts for the scene tests: the bundled table (top z 0.74, x 0.35..1.25,
// y −0.5..0.5) and robot, with the given objects.
#pragma once

#include <cstdio>
#include <string>

#include "tabula/scene/scene_io.hpp"

namespace tabula::scene::test {

inline constexpr double kTableTop = 0.74;

inline std::string scene_text(const std::string& objects, const std::string& extra = "") {
  return R"({"format": "tabula-scene/1",
  "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 1.0]},
  "objects": [)" +
         objects + R"(],
  "robot": {"model": "wam", "base": {"xyz": [0.06, 0.0, 1.071], "rpy": [0, 0, 0]}})" +
         extra + "}";
}

inline std::string number(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

/// An axis-aligned box centred at (x, y, z).
inline std::string box(const std::string& id, double x, double y, double z, double sx = 0.06,
                       double sy = 0.06, double sz = 0.06) {
  return R"({"id": ")" + id + R"(", "shape": "box", "size": [)" + number(sx) + ", " + number(sy) +
         ", " + number(sz) + R"(], "pose": {"xyz": [)" + number(x) + ", " + number(y) + ", " +
         number(z) + R"(], "rpy": [0, 0, 0]}})";
}

/// An axis-aligned box resting on the table when sink = 0 (sink > 0: into it; < 0: above it).
inline std::string box_on_table(const std::string& id, double x, double y, double sink = 0,
                                double size = 0.06) {
  return box(id, x, y, kTableTop + size / 2 - sink, size, size, size);
}

/// The SceneError message of parsing text, or "no error".
inline std::string error_of(const std::string& text) {
  try {
    (void)parse_scene(text);
  } catch (const SceneError& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace tabula::scene::test
