// tabula::scene — reading, validating and writing scene files (format "tabula-scene/1").
//
//   { "format": "tabula-scene/1",
//     "table":  {"pose": {"xyz": [0.8, 0.0, 0.74], "rpy": [0, 0, 0]}, "size": [0.9, 1.0]},
//     "objects": [ {"id": "box1", "shape": "box", "size": [0.06, 0.15, 0.06], "pose": {...}},
//                  {"id": "can", "shape": "cylinder", "radius": 0.03, "height": 0.05, "pose": {...}},
//                  {"id": "part", "shape": "convex", "vertices": [[x, y, z], ...], "pose": {...}} ],
//     "robot": {"model": "wam", "base": {"xyz": [...], "rpy": [...]}},
//     "gripper": {"preset": "default", ...overrides}, "planning": {...overrides},
//     "camera": {"pose": {"xyz": [...], "rpy": [...]},                       (optional, rendering)
//                "intrinsics": {"width": 640, "height": 480, "fx": 525, "fy": 525,
//                               "cx": 319.5, "cy": 239.5}} }
//
// Validation errors are one line naming the file and the field:
//   scene.json: objects[2].size: expected 3 positive numbers
//   scene.json: objects[2].size: 1e-12 is out of range [0.0001, 10] m
// Every length is checked against its physical range (parameters.hpp), so that the geometry
// never meets a size its tolerances cannot handle; a geometry failure while loading is still a
// SceneError naming the object. A key twice in one JSON object is an error
// ("objects[1].pose: duplicate key \"xyz\""); syntax errors and bytes that are not UTF-8 give
// the line and column. Tokens from the file are cut to 40 characters in messages.
// Loading takes O(n log n) for n objects (a spatial grid over the footprints).
// Loading snaps resting objects onto their support (table or object below) when they float or
// sink by up to planning.contact_tolerance, and records a note; deeper interpenetration between
// objects or with the table, and objects whose footprint centre is off the table, are errors.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "tabula/scene/scene.hpp"

namespace tabula::scene {

inline constexpr const char* kSceneFormat = "tabula-scene/1";

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Scene parse_scene(std::string_view json_text, const std::string& file = "scene.json");
Scene read_scene_file(const std::filesystem::path& path);

/// A pinhole depth camera's image size (pixels) and intrinsics (pixels), Kinect/OpenNI's by
/// default (as in real Kinect clouds). Pixel (u, v) sees the ray (u − cx)/fx, (v − cy)/fy, 1.
struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 525.0;
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;
};

/// A scene file's optional "camera" field, used by `tabula render`. The pose is X_WC of the
/// camera's optical frame (x right, y down, z forward): a camera looking horizontally along the
/// world's +x has rpy [-pi/2, 0, -pi/2]. Without a pose, the renderer places its default camera.
/// Each intrinsic is optional (the default above otherwise); width and height are integers in
/// [1, 8192], fx and fy in [1, 100000] px, cx in [0, width], cy in [0, height].
struct SceneCamera {
  std::optional<geometry::Pose> X_WC;
  CameraIntrinsics intrinsics;
};

/// The "camera" field of a scene file (std::nullopt when it has none), validated as
/// parse_scene validates it: SceneError "FILE: camera.intrinsics.fx: ..." on a bad one.
std::optional<SceneCamera> parse_scene_camera(std::string_view json_text,
                                              const std::string& file = "scene.json");
std::optional<SceneCamera> read_scene_camera(const std::filesystem::path& path);
struct SceneLoadOptions {
  /// Neither snap objects onto their supports nor refuse floating, sinking or interpenetrating
  /// ones (objects must still stand over the table): a physics simulation settles them
  /// (`--settle`, sim/mujoco/settle.hpp).
  bool leave_to_physics = false;
};
Scene parse_scene(std::string_view json_text, const std::string& file,
                  const SceneLoadOptions& options);
Scene read_scene_file(const std::filesystem::path& path, const SceneLoadOptions& options);

/// The scene as JSON text in the same format (parse_scene(write_scene(s)) == s up to notes).
std::string write_scene(const Scene& scene);

}  // namespace tabula::scene
