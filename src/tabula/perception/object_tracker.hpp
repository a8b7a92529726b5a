// tabula::perception — stable object ids across the observations of a closed loop on perceived
// objects (issue 9, item 6). Each observation's objects (ids "obj0", "obj1", … in segment order,
// which change from one cloud to the next) are associated with the objects tracked so far by
// footprint overlap (intersection over union in x-y), greedily, the largest overlap first, each
// at least kMinAssociationIoU; the object the last push moved is compared at the place the
// push sent it. An associated object keeps its id; a new one gets the next "objN".
//
// Change detection with a tolerance (perceived poses jitter from cloud to cloud): an associated
// object whose footprint centroid moved less than kUnchangedShift_m, whose top moved less than
// kUnchangedTop_m and whose footprints overlap at least kUnchangedIoU is reported exactly as
// before (same shape, same pose), so the incremental facts (predicates::update_predicates) and
// the IK cache see it unchanged.
//
// Removal: an object counts as removed when an executed grasp took it (removed()), not because
// it was not seen: an object not seen (hidden, or merged into a neighbour's segment) is kept
// with its last model for kMaxUnseenObservations observations, unless its footprint overlaps an
// object seen now; after that it is dropped (it left the table).
#pragma once

#include <string>
#include <vector>

#include "tabula/geometry/pose.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::perception {

/// Least footprint IoU of an association: perceived footprints of the same object overlap far
/// more (≥ 0.7 by the perception tests' figures); neighbours touching overlap far less.
inline constexpr double kMinAssociationIoU = 0.3;
/// Unchanged within: perceived centroids jitter by 1–3 mm between Kinect clouds at 0.6–1 m; an
/// object moved by a push (at least planning.min_push, 1 cm by default) moves more.
inline constexpr double kUnchangedShift_m = 0.005;
inline constexpr double kUnchangedTop_m = 0.005;
inline constexpr double kUnchangedIoU = 0.8;
/// Observations an unseen object is kept for.
inline constexpr int kMaxUnseenObservations = 2;

class ObjectTracker {
 public:
  /// The objects of one observation with stable ids, in the order they were first seen (ids)
  /// (`perceived` ids are ignored). keep_models false: every object as perceived now, with its
  /// id, and no unseen object kept (when the kept models do not fit with the fresh ones).
  std::vector<scene::SceneObject> update(const std::vector<scene::SceneObject>& perceived,
                                         bool keep_models = true);
  /// An executed grasp took the object of this id: it is gone for good.
  void removed(const std::string& id);
  /// An executed push was planned to move the object of this id by moved_W (compared there).
  void pushed(const std::string& id, const geometry::Vec3& moved_W);
  /// Forget tracks: the next update sees everything as new.
  void clear() { tracks_.clear(); }

 private:
  struct Track {
    scene::SceneObject object;
    int unseen = 0;
    int serial = 0;  ///< N of its id "objN": the order objects are reported in
    geometry::Vec3 expected_shift_W = geometry::Vec3::Zero();
  };
  std::vector<Track> tracks_;
  int next_id_ = 0;
};

}  // namespace tabula::perception
