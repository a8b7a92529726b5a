// Scene loading on hostile input (issue 11): physical ranges with readable numbers, geometry
// failures as SceneErrors naming the object, duplicate JSON keys, bytes that are not UTF-8,
// long tokens cut in messages, and the generator's "does not fit" message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "scene/scene_test_util.hpp"
#include "tabula/scene/generate.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::scene {
namespace {

using test::box;
using test::box_on_table;
using test::error_of;
using test::scene_text;
using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string box_sized(const std::string& size) {
  return R"({"id": "b", "shape": "box", "size": )" + size +
         R"(, "pose": {"xyz": [0.8, 0, 0.77], "rpy": [0, 0, 0]}})";
}

std::string with_table(const std::string& table, const std::string& objects = "",
                       const std::string& extra = "") {
  return R"({"format": "tabula-scene/1", "table": )" + table + R"(, "objects": [)" + objects +
         R"(], "robot": {"model": "wam", "base": {"xyz": [0.06, 0.0, 1.071], "rpy": [0, 0, 0]}})" +
         extra + "}";
}

// ---- item 3 / 15: lengths in physical ranges, never a geometry exception ----------------------

TEST(SceneRanges, ObjectSizesOutOfRangeAreNamedWithReadableNumbers) {
  const std::string good = box_on_table("a", 0.6, 0.0) + "," + box_on_table("c", 0.7, 0.3) + ",";
  EXPECT_EQ(error_of(scene_text(good + box_sized("[0.06, 1e-12, 0.06]"))),
            "scene.json: objects[2].size: 1e-12 is out of range [0.0001, 10] m");
  EXPECT_EQ(error_of(scene_text(box_sized("[1e308, 0.06, 0.06]"))),
            "scene.json: objects[0].size: 1e+308 is out of range [0.0001, 10] m");
  EXPECT_EQ(error_of(scene_text(box_sized("[0.06, 0.06, 12345678901234567890123456789]"))),
            "scene.json: objects[0].size: 1.23457e+28 is out of range [0.0001, 10] m");
  EXPECT_EQ(error_of(scene_text(R"({"id": "c", "shape": "cylinder", "radius": 1e-12,
      "height": 0.05, "pose": {"xyz": [0.9, 0.2, 0.765], "rpy": [0, 0, 0]}})")),
            "scene.json: objects[0].radius: 1e-12 is out of range [0.0001, 5] m");
  EXPECT_EQ(error_of(scene_text(R"({"id": "c", "shape": "cylinder", "radius": 0.03,
      "height": 11, "pose": {"xyz": [0.9, 0.2, 0.765], "rpy": [0, 0, 0]}})")),
            "scene.json: objects[0].height: 11 is out of range [0.0001, 10] m");
  // The bounds themselves are accepted.
  EXPECT_EQ(error_of(scene_text(box("t", 0.8, 0, 0.74 + 0.00005, 0.0001, 0.0001, 0.0001))),
            "no error");
}

TEST(SceneRanges, PosesOutOfRange) {
  EXPECT_EQ(error_of(scene_text(R"({"id": "b", "shape": "box", "size": [0.06, 0.06, 0.06],
      "pose": {"xyz": [0.8, -1e300, 0.77], "rpy": [0, 0, 0]}})")),
            "scene.json: objects[0].pose.xyz: -1e+300 is out of range [-1000, 1000] m");
  EXPECT_EQ(error_of(scene_text(R"({"id": "b", "shape": "box", "size": [0.06, 0.06, 0.06],
      "pose": {"xyz": [0.8, 0, 0.77], "rpy": [0, 0, 1e20]}})")),
            "scene.json: objects[0].pose.rpy: 1e+20 is out of range [-10, 10] rad");
  EXPECT_EQ(error_of(with_table(R"({"pose": {"xyz": [2000, 0, 0.74], "rpy": [0, 0, 0]},
      "size": [0.9, 1]})")),
            "scene.json: table.pose.xyz: 2000 is out of range [-1000, 1000] m");
}

TEST(SceneRanges, ConvexVerticesAtPlusMinus1e300AreOutOfRangeNotCoplanar) {
  EXPECT_EQ(error_of(scene_text(R"({"id": "p", "shape": "convex",
      "vertices": [[-1e300, 0, 0], [1e300, 0, 0], [0, 1e300, 0], [0, 0, 1e300]],
      "pose": {"xyz": [0.8, 0, 0.74], "rpy": [0, 0, 0]}})")),
            "scene.json: objects[0].vertices[0]: -1e+300 is out of range [-10, 10] m");
}

TEST(SceneRanges, ConvexSolidsThinnerThanTheLeastLengthAreRejected) {
  EXPECT_EQ(error_of(scene_text(R"({"id": "p", "shape": "convex",
      "vertices": [[0, 0, 0], [0.05, 0, 0], [0, 0.05, 0], [0, 0, 1e-6]],
      "pose": {"xyz": [0.8, 0, 0.74], "rpy": [0, 0, 0]}})")),
            "scene.json: objects[0].vertices: the solid is 1e-06 m thin, out of range "
            "[0.0001, 10] m");
}

TEST(SceneRanges, TableSizeAndMaxPush) {
  const std::string pose = R"({"pose": {"xyz": [0.8, 0, 0.74], "rpy": [0, 0, 0]}, "size": )";
  EXPECT_EQ(error_of(with_table(pose + "[2e6, 1]}")),
            "scene.json: table.size: 2e+06 is out of range [0.1, 100] m");
  EXPECT_EQ(error_of(with_table(pose + "[1, 0.01]}")),
            "scene.json: table.size: 0.01 is out of range [0.1, 100] m");
  // The issue's huge table with a huge push: a clean error at load.
  EXPECT_EQ(error_of(with_table(pose + "[1e6, 1e6]}", "", R"(, "planning": {"max_push": 1e6})")),
            "scene.json: table.size: 1e+06 is out of range [0.1, 100] m");
  EXPECT_EQ(error_of(with_table(pose + "[100, 100]}", "", R"(, "planning": {"max_push": 1e6})")),
            "scene.json: planning.max_push: 1e+06 is out of range [0.0001, 10] m");
  EXPECT_EQ(error_of(with_table(pose + "[0.3, 0.4]}", "", R"(, "planning": {"max_push": 0.6})")),
            "scene.json: planning.max_push: 0.6 m is longer than the table's diagonal (0.5 m)");
  // The default max_push (0.6 m) is not held against a small table.
  EXPECT_EQ(error_of(with_table(pose + "[0.3, 0.4]}")), "no error");
}

TEST(SceneRanges, GripperAndPlanningParameters) {
  EXPECT_EQ(error_of(scene_text("", R"(, "gripper": {"finger_width": 1e-12})")),
            "scene.json: gripper.finger_width: 1e-12 is out of range [0.0001, 1] m");
  EXPECT_EQ(error_of(scene_text("", R"(, "gripper": {"palm_height": 3})")),
            "scene.json: gripper.palm_height: 3 is out of range [0.0001, 1] m");
  EXPECT_EQ(error_of(scene_text("", R"(, "planning": {"contact_tolerance": 0.5})")),
            "scene.json: planning.contact_tolerance: 0.5 is out of range [0, 0.01] m");
  EXPECT_EQ(error_of(scene_text("", R"(, "planning": {"cost_gain": 1e9})")),
            "scene.json: planning.cost_gain: 1e+09 is out of range [0.001, 10000] 1/m");
  EXPECT_EQ(error_of(scene_text("", R"(, "planning": {"cost_gain": 1000})")),
            "scene.json: planning.cost_gain: cost_gain × safe_distance = 50 is out of range "
            "[0, 21] (the dearest push would cost e^50)");
  EXPECT_EQ(error_of(scene_text("", R"(, "planning": {"cost_gain": 300, "safe_distance": 0.1})")),
            "scene.json: planning.cost_gain: cost_gain × safe_distance = 30 is out of range "
            "[0, 21] (the dearest push would cost e^30)");
  // Existing messages for the sign come first.
  EXPECT_EQ(error_of(scene_text("", R"(, "planning": {"max_push": -1})")),
            "scene.json: planning.max_push: expected a positive number");
}

TEST(SceneRanges, GeometryFailuresNeverEscapeAsOtherExceptions) {
  // Every shape in range builds; nothing but SceneError leaves parse_scene for these.
  for (const std::string& object :
       {box_sized("[1e-12, 1e-12, 1e-12]"), box_sized("[1e308, 1e308, 1e308]"),
        std::string(R"({"id": "p", "shape": "convex", "vertices": [[0,0,0],[0,0,0],[0,0,0],[0,0,0]],
                        "pose": {"xyz": [0.8, 0, 0.74], "rpy": [0, 0, 0]}})")}) {
    EXPECT_THROW((void)parse_scene(scene_text(object)), SceneError) << object;
  }
}

// ---- item 21: duplicate JSON keys -------------------------------------------------------------

TEST(SceneJson, DuplicateKeysAnywhereAreErrorsNamingThePath) {
  EXPECT_EQ(error_of(scene_text(box_on_table("a", 0.6, 0.0) + R"(,
      {"id": "b", "shape": "box", "size": [0.06, 0.06, 0.06],
       "pose": {"xyz": [0.8, 0, 0.77], "rpy": [0, 0, 0], "xyz": [0.9, 0, 0.77]}})")),
            R"(scene.json: objects[1].pose: duplicate key "xyz")");
  EXPECT_EQ(error_of(R"({"format": "tabula-scene/1", "format": "tabula-scene/1"})"),
            R"(scene.json: duplicate key "format")");
  EXPECT_EQ(error_of(scene_text("", R"(, "planning": {"max_push": 0.5, "max_push": 0.4})")),
            R"(scene.json: planning: duplicate key "max_push")");
  EXPECT_EQ(error_of(R"({"format": "tabula-scene/1",
                          "x": [[1, {"a": 1}], [2, {"a": 1, "a": 2}]]})"),
            R"(scene.json: x[1][1]: duplicate key "a")");
}

TEST(SceneJson, ObjectsWithHundredsOfKeysStopAtTheLimit) {
  std::string members;
  for (int i = 0; i < 100000; ++i) members += R"("k)" + std::to_string(i) + R"(": 0, )";
  EXPECT_EQ(error_of(R"({"format": "tabula-scene/1", "table": {)" + members + "}}"),
            "scene.json: table: more than 64 fields");
}

TEST(SceneJson, NestingIsCapped) {
  EXPECT_EQ(error_of(R"({"format": "tabula-scene/1", "x": )" + std::string(1000000, '[')),
            "scene.json: x[0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0]"
            "[0][0][0][0][0][0][0]: nested deeper than 32 levels");
}

// ---- bytes that are not UTF-8, long tokens ----------------------------------------------------

TEST(SceneJson, BytesThatAreNotUtf8AreAJsonErrorWithLineAndColumn) {
  const std::string id = "ab\xff\xfe";
  const std::string error =
      error_of(scene_text("\n" + box_on_table("x", 0.6, 0.0) + ",\n" +
                          R"({"id": ")" + id + R"(", "shape": "box"})"));
  EXPECT_THAT(error, StartsWith("scene.json: line 5, column 11: "));
  EXPECT_THAT(error, HasSubstr("invalid JSON (syntax error while parsing value - invalid string: "
                               "ill-formed UTF-8 byte; last read: '\"ab\\xFF')"));
  EXPECT_THAT(error_of("\xc3\x28"), StartsWith("scene.json: line 1, column 1: invalid JSON ("));
}

TEST(SceneJson, LongTokensAreCutInMessages) {
  const std::string long_key(100000, 'k');
  const std::string error = error_of(R"({"format": "tabula-scene/1", ")" + long_key + R"(": 1})");
  EXPECT_EQ(error, "scene.json: " + std::string(40, 'k') + "…: unknown field");
  const std::string long_string = R"({"format": ")" + std::string(100000, 's') + "\n";
  const std::string syntax = error_of(long_string);
  EXPECT_LT(syntax.size(), 300u) << syntax;
  EXPECT_THAT(syntax, HasSubstr(std::string(39, 's') + "…'"));
  const std::string long_id(5000, 'i');
  EXPECT_EQ(error_of(scene_text(box_on_table(long_id, 0.6, 0.0) + "," +
                                box_on_table(long_id, 0.8, 0.0))),
            "scene.json: objects[1].id: duplicate id \"" + std::string(40, 'i') + "…\"");
}

// ---- item 17: the generator says what limits it -----------------------------------------------

TEST(GenerateMessages, SaysWhenTheTableIsTheLimit) {
  GenerateOptions options;
  options.objects = 400;
  options.spread = 0.6;
  try {
    (void)generate_scene(options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), StartsWith("400 objects do not fit on the 0.9 × 1 m table (the "
                                         "spread 0.6 m already covers the whole table; placed "));
    EXPECT_THAT(error.what(), HasSubstr(": use fewer --objects or a higher --stack-prob (the "
                                        "generator's table is fixed)"));
  }
}

}  // namespace
}  // namespace tabula::scene
