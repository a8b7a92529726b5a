// Gripper presets.
#include "tabula/scene/parameters.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace tabula::scene {
namespace {

TEST(GripperPreset, DefaultIsTheStructDefaults) {
  const GripperParameters preset = gripper_preset("default");
  const GripperParameters defaults;
  EXPECT_EQ(preset.preset, "default");
  EXPECT_EQ(preset.opening, 0.10);
  EXPECT_EQ(preset.opening, defaults.opening);
  EXPECT_EQ(preset.closed_opening, defaults.closed_opening);
  EXPECT_EQ(preset.finger_width, defaults.finger_width);
  EXPECT_EQ(preset.finger_depth, defaults.finger_depth);
  EXPECT_EQ(preset.finger_length, defaults.finger_length);
  EXPECT_EQ(preset.palm_height, defaults.palm_height);
  EXPECT_EQ(preset.width_margin, defaults.width_margin);
}

TEST(GripperPreset, OriginalOpensSevenCentimetres) {
  const GripperParameters preset = gripper_preset("original");
  const GripperParameters defaults;
  EXPECT_EQ(preset.preset, "original");
  EXPECT_EQ(preset.opening, 0.07);
  EXPECT_EQ(preset.closed_opening, defaults.closed_opening);
  EXPECT_EQ(preset.finger_width, defaults.finger_width);
  EXPECT_EQ(preset.finger_depth, defaults.finger_depth);
  EXPECT_EQ(preset.finger_length, defaults.finger_length);
  EXPECT_EQ(preset.palm_height, defaults.palm_height);
  EXPECT_EQ(preset.width_margin, defaults.width_margin);
}

TEST(GripperPreset, UnknownNameIsAnError) {
  try {
    (void)gripper_preset("x");
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "unknown gripper preset 'x' (expected default or original)");
  }
  EXPECT_THROW((void)gripper_preset("Default"), std::invalid_argument);
}

}  // namespace
}  // namespace tabula::scene
