#include "tabula/scene/parameters.hpp"

#include <stdexcept>

namespace tabula::scene {
namespace {

/// The paper's WAM gripper: the same fingers, but they open only 7 cm.
constexpr double kOriginalOpening = 0.07;

}  // namespace

GripperParameters gripper_preset(const std::string& name) {
  GripperParameters gripper;
  if (name == "default") return gripper;
  if (name == "original") {
    gripper.preset = name;
    gripper.opening = kOriginalOpening;
    return gripper;
  }
  throw std::invalid_argument("unknown gripper preset '" + name +
                              "' (expected default or original)");
}

}  // namespace tabula::scene
