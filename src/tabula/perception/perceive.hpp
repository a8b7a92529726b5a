// tabula::perception — from a tabletop cloud to a scene the predicates consume.
//
// The world frame W: the camera pose X_WC from the setup file, else from the cloud (its
// VIEWPOINT, as `tabula render` writes it), else from the table plane (issue 9, item 2): z up =
// the plane's normal towards the camera, origin at the centre of the table's visible extent on
// the plane (so the table top is z = 0), x away from the camera. The table: the axis-aligned
// extent (in W) of the plane's inliers, top at their mean height. The robot, unless the setup
// names it: as in the bundled scenes (paper_fig1), kRobotBehindEdge_m behind the table edge
// nearest the camera and kRobotAboveTable_m above the top, facing the table.
//
// Objects (the paper's occlusion model): each segment's convex hull of its visible points and
// of their projections onto its support — the table, or for an object standing on another
// (its robust lowest point more than kStackGap_m above the table, over another object's
// footprint) the robust top of the one below, where the lower one's model also ends. Two
// models that still interpenetrate are touching objects when their footprints overlap by at
// most kMaxTouchOverlap_m (1.5 cm): both are cut at the overlap's middle; else one object in
// two segments: merged. Pose: yaw of the longer side of the footprint's smallest-area bounding
// rectangle (not the points' principal axis: PCA has no axis for a square footprint and often
// gives its diagonal), translation at the rectangle's centre, mid-height.
// Ids "obj0", "obj1", … in segment order. The scene then goes through the scene files'
// validation and settling (written and parsed back), so a perceived scene is exactly a scene file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "tabula/perception/point_cloud.hpp"
#include "tabula/perception/segmentation.hpp"
#include "tabula/scene/scene.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::perception {

inline constexpr const char* kSetupFormat = "tabula-setup/1";

/// A setup file (format tabula-setup/1): what is not observed. Every field optional:
///   {"format": "tabula-setup/1",
///    "camera": {"pose": {"xyz": [...], "rpy": [...]}, "intrinsics": {...}},   (as in scenes)
///    "robot": {...}, "gripper": {...}, "planning": {...}}                     (as in scenes)
struct Setup {
  std::optional<scene::SceneCamera> camera;
  std::string file;            ///< for messages
  std::string robot_json;      ///< the fields as JSON text, validated with the scene
  std::string gripper_json;
  std::string planning_json;
};

/// Reads and checks a setup file. Throws scene::SceneError ("setup.json: camera.pose.xyz: ...").
Setup read_setup_file(const std::filesystem::path& path);

struct PerceiveOptions {
  SegmentationMethod method = SegmentationMethod::Euclidean;
  std::optional<Setup> setup;
};

struct PerceivedScene {
  scene::Scene scene;
  Segmentation segmentation;
  geometry::Pose X_WC = geometry::Pose::Identity();
  /// Where X_WC came from: "setup", "viewpoint" or "table plane".
  std::string frame_source;
  double model_ms = 0;
};

/// Throws CloudError (no table plane, no usable object) or scene::SceneError (the setup's robot,
/// gripper or planning fields; a perceived scene the scene checks refuse), naming `file`.
PerceivedScene perceive(const PointCloud& cloud, const PerceiveOptions& options,
                        const std::string& file);

/// The cloud's points with the segmentation's labels (0 background, 1 table, 2… objects).
PointCloud labelled_cloud(const PointCloud& cloud, const Segmentation& segmentation);

}  // namespace tabula::perception
