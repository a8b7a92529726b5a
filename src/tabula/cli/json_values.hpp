// The CLI's JSON for geometric values: vectors as [x, y, z], poses as {"xyz", "rpy"} (the scene
// files' convention, geometry/pose.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include "json_text.hpp"

#include "tabula/geometry/pose.hpp"

namespace tabula::cli {

inline nlohmann::json vec(const geometry::Vec3& v) { return {v.x(), v.y(), v.z()}; }

inline nlohmann::json pose_json(const geometry::Pose& X) {
  return {{"xyz", vec(X.translation())}, {"rpy", vec(geometry::rpy_from_rotation(X.linear()))}};
}

}  // namespace tabula::cli
