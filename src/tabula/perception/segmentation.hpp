// tabula::perception — segmenting a tabletop cloud: the table plane, then the objects on it.
//
//   1. Table plane: RANSAC (PCL, distance threshold kPlaneThreshold_m = 1 cm, as the original)
//      on a subsample (every kPlaneSubsample-th pixel of an organized cloud in each direction,
//      at most kMaxPlaneSamples points of an unorganized one), refined by least squares twice:
//      on the subsample's points within the threshold, then on every point within it (moments
//      summed in one pass, no copy). With a known "up" (the camera pose), only planes within
//      kMaxTableTilt_deg of horizontal are considered (walls and box sides are not tables).
//      The normal is turned towards the camera.
//   2. Candidates: points kMinHeight_m to kMaxHeight_m above the plane whose projection lies in
//      the 2-D convex hull of the table's inliers.
//   3. Objects: Euclidean clusters of the candidates, linking points closer than
//      kClusterTolerance_m — through the pixel grid (4-neighbourhood) in an organized cloud,
//      a k-d tree (PCL) otherwise; clusters under kMinClusterPoints points (the original's 200)
//      or whose centroid is farther than max_range_m from the camera (far furniture) are dropped.
//      Organized clouds: each cluster is then split along concave creases (crease_split.hpp),
//      which parts touching objects and stacks (a box on another's top, a taller box beside a
//      lower one) but not two boxes of equal height with flush faces (no crease).
//      Before the filters, parts of one object seen apart are merged (merge_parts in the .cpp: a
//      segment mostly inside another's footprint at overlapping heights; a small floating piece
//      within 3 cm of a larger one, at its heights, whose bottom is not hidden by a third and
//      that is not a thin flat top (a hidden box's top face over a nearer box), joined to one
//      segment only; a piece resting over another's top that is not flat — a bottle's cap on its
//      shoulder, a carton's gable — rather than a box's flat top).
//   Lccp: supervoxels + LCCP (PCL) on the candidates instead of step 3, with the original's
//      parameters (voxel 5 mm, seed 2 cm, weights colour 0 / spatial 1 / normal 4, concavity
//      tolerance 15°, smoothness 0.1, sanity check on), the same size and range filters.
// Labels: 0 invalid or background, 1 table, 2… one per object (ordered by their first point).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "tabula/perception/point_cloud.hpp"

namespace tabula::perception {

enum class SegmentationMethod { Euclidean, Lccp };

struct SegmentationOptions {
  SegmentationMethod method = SegmentationMethod::Euclidean;
  /// The world's up direction in the camera frame, when the camera pose is known.
  std::optional<Eigen::Vector3d> up_C;
  /// Objects farther than this from the camera (cluster centroid) are not on the table.
  double max_range_m = 1.5;
};

struct Segmentation {
  /// The table plane n·p + d = 0 in the camera frame, |n| = 1, the camera on the positive side.
  Eigen::Vector3d normal_C = Eigen::Vector3d::UnitZ();
  double offset = 0;
  /// Per point of the cloud: 0 invalid or background, 1 table, 2… objects.
  std::vector<std::uint32_t> labels;
  int object_count = 0;
  /// The table inliers' 2-D hull in the plane's basis (plane_basis()), counter-clockwise.
  std::vector<Eigen::Vector2d> table_hull;
  double plane_ms = 0;
  double segmentation_ms = 0;

  double height(const Eigen::Vector3f& p_C) const { return normal_C.dot(p_C.cast<double>()) + offset; }
};

/// Two unit vectors spanning the plane with normal n (e1 × e2 = n), deterministic.
std::pair<Eigen::Vector3d, Eigen::Vector3d> plane_basis(const Eigen::Vector3d& n);

/// Throws CloudError (naming `file`) when no table plane is found.
Segmentation segment(const PointCloud& cloud, const SegmentationOptions& options,
                     const std::string& file);

}  // namespace tabula::perception
