// System tests of issue 11's scene-loading items: extreme sizes, a needle-thin gripper, vertices
// at ±1e300, a huge table, duplicate keys and bytes that are not UTF-8 are a clean exit 31 with
// a one-line message naming the field (never an abort); generate says what limits it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;

using tabula::test::CommandRun;
using tabula::test::slurp;

/// A scene with the bundled table and robot, these objects, and extra members.
std::string scene(const std::string& objects, const std::string& extra = "",
                  const std::string& table_size = "[0.9, 1.0]") {
  return R"({"format": "tabula-scene/1",
  "table": {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": )" +
         table_size + R"(},
  "objects": [)" + objects + R"(],
  "robot": {"model": "wam", "base": {"xyz": [0.06, 0.0, 1.071], "rpy": [0, 0, 0]}})" +
         extra + "}";
}

std::string box(const std::string& size) {
  return R"({"id": "b", "shape": "box", "size": )" + size +
         R"(, "pose": {"xyz": [0.8, 0, 0.77], "rpy": [0, 0, 0]}})";
}

const std::string kCube = box("[0.06, 0.06, 0.06]");

class HardeningSceneCli : public tabula::test::CliTest {
 protected:
  /// Runs `tabula COMMAND scene.json` on text; expects exit 31, the message, no stdout, and
  /// the scene file unchanged.
  void expect_bad_input(const std::string& command, const std::string& text,
                        const std::string& message) {
    const std::string path = write("scene.json", text);
    const CommandRun r = run(command + " scene.json");
    EXPECT_EQ(r.exit_code, 31) << command << ": " << r.err;
    EXPECT_EQ(r.err, "tabula " + command + ": scene.json: " + message + "\n");
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(slurp(path), text);
  }
};

TEST_F(HardeningSceneCli, ExtremeObjectSizesAreOutOfRangeNotAnAbort) {
  for (const char* command : {"plan", "clear"}) {
    expect_bad_input(command, scene(box("[1e-12, 0.06, 0.06]")),
                     "objects[0].size: 1e-12 is out of range [0.0001, 10] m");
    expect_bad_input(command, scene(box("[0.06, 1e308, 0.06]")),
                     "objects[0].size: 1e+308 is out of range [0.0001, 10] m");
    expect_bad_input(command, scene(box("[0.06, 0.06, 12345678901234567890123456789]")),
                     "objects[0].size: 1.23457e+28 is out of range [0.0001, 10] m");
  }
}

TEST_F(HardeningSceneCli, ANeedleThinGripperIsOutOfRangeNotAnInternalError) {
  for (const char* command : {"plan", "clear"}) {
    expect_bad_input(command, scene(kCube, R"(, "gripper": {"finger_width": 1e-12})"),
                     "gripper.finger_width: 1e-12 is out of range [0.0001, 1] m");
  }
}

TEST_F(HardeningSceneCli, VerticesAtPlusMinus1e300AreOutOfRangeNotCoplanar) {
  expect_bad_input("plan", scene(R"({"id": "p", "shape": "convex",
      "vertices": [[0, 0, 0], [1e300, 0, 0], [0, -1e300, 0], [0, 0, 1e300]],
      "pose": {"xyz": [0.8, 0, 0.74], "rpy": [0, 0, 0]}})"),
                   "objects[0].vertices[1]: 1e+300 is out of range [-10, 10] m");
}

TEST_F(HardeningSceneCli, AHugeTableWithAHugePushIsACleanErrorAtLoad) {
  for (const char* command : {"plan", "clear"}) {
    expect_bad_input(command, scene(kCube, R"(, "planning": {"max_push": 1e6})", "[1e6, 1e6]"),
                     "table.size: 1e+06 is out of range [0.1, 100] m");
    expect_bad_input(command, scene(kCube, "", "[2e6, 1]"),
                     "table.size: 2e+06 is out of range [0.1, 100] m");
    expect_bad_input(command, scene(kCube, R"(, "planning": {"max_push": 1e6})", "[100, 100]"),
                     "planning.max_push: 1e+06 is out of range [0.0001, 10] m");
  }
}

TEST_F(HardeningSceneCli, DuplicateKeysAreErrors) {
  for (const char* command : {"plan", "clear"}) {
    expect_bad_input(command, scene(kCube + R"(, {"id": "c", "shape": "box",
        "size": [0.06, 0.06, 0.06], "pose": {"xyz": [0.6, 0, 0.77], "rpy": [0, 0, 0],
        "xyz": [0.9, 0, 0.77]}})"),
                     R"(objects[1].pose: duplicate key "xyz")");
  }
}

TEST_F(HardeningSceneCli, BytesThatAreNotUtf8AreAJsonErrorWithLineAndColumn) {
  const std::string text = scene("\n" + kCube + ",\n" + R"({"id": "c)" + std::string("\xff\xfe") +
                                 R"(", "shape": "box"})");
  const std::string path = write("scene.json", text);
  const CommandRun r = run("plan scene.json");
  EXPECT_EQ(r.exit_code, 31) << r.err;
  EXPECT_EQ(r.err.rfind("tabula plan: scene.json: line 5, column 10: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("ill-formed UTF-8 byte; last read: '\"c\\xFF')\n"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(slurp(path), text);
}

TEST_F(HardeningSceneCli, GenerateSaysTheTableIsTheLimitAndWhatToChange) {
  const CommandRun r = run("generate --objects 400 --spread 0.6 -o out.json");
  EXPECT_EQ(r.exit_code, 30);
  EXPECT_EQ(r.err.rfind("tabula generate: 400 objects do not fit on the 0.9 × 1 m table (the "
                        "spread 0.6 m already covers the whole table; placed ",
                        0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find(": use fewer --objects or a higher --stack-prob (the generator's table is "
                       "fixed)\n"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out.json"));
  const CommandRun small = run("generate --objects 100 --spread 0.1");
  EXPECT_EQ(small.exit_code, 30);
  EXPECT_EQ(small.err.rfind("tabula generate: 100 objects do not fit within the spread 0.1 m on "
                            "the 0.9 × 1 m table; placed ",
                            0),
            0u)
      << small.err;
  EXPECT_NE(small.err.find(": use a larger --spread (0.5 m covers the whole table), fewer "
                           "--objects or a higher --stack-prob\n"),
            std::string::npos)
      << small.err;
  EXPECT_EQ(small.out, "");
}

}  // namespace
