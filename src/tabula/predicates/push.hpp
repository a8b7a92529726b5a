// tabula::predicates — the push pose and the push-length scan, defined once for the predicates,
// the IK check and the executors. World frame W, metres.
//
// A push of object o along the unit horizontal direction d: the closed gripper, pointing down,
// closing axis G x along d, stands with its fingertip-plane centre push_backoff + push_gap behind
// o's back face (push_backoff is half the closed gripper's outer width along x for the default
// gripper, so its front face is push_gap short of o). It travels push_travel(L) = L + push_gap:
// the gap first, then o moves with it by L. Fingertips at push_tip_clearance above the table, or
// push_below_top below o's top when that is higher.
//
// The length L ("push until graspable") is the least s of the scan grid
// {min_push, min_push + kPushScanStep, …, min(max_push, table edge)} at which o (translated by
// s·d) is graspable and clear of every other object's grasp, ignoring blockers(s); each blocker
// query is exact: one swept-hull query over the whole of [0, s].
#pragma once

#include <vector>

#include "tabula/geometry/pose.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::predicates {

/// Spacing of the candidate push lengths (metres); the last candidate is the scan's end itself.
inline constexpr double kPushScanStep = 0.005;
/// Most candidates one push scan may have (2^20: a scan of about 5 km at kPushScanStep, far
/// beyond any table, while its list stays at 8 MB). A scan that would need more is an error
/// (std::invalid_argument, "planning.max_push: object ID dirK: …"), not a coarser grid: the
/// lengths stay the documented multiples of kPushScanStep, so a fact never depends on the size.
inline constexpr int kMaxPushScanCandidates = 1 << 20;

/// Distance from the footprint's area centroid back to o's back face, along d (support function
/// of the footprint in direction −d, relative to the centroid).
double back_face_distance(const ObjectModel& object, const geometry::Vec3& direction_W);

/// The closed gripper's pose at the start of a push of object along direction_W (unit, horizontal).
geometry::Pose push_start_pose(const ObjectModel& object, const geometry::Vec3& direction_W,
                               double table_top_z, const scene::PlanningParameters& planning);

/// The closed gripper's pose at the start of a pull of object along direction_W (unit,
/// horizontal; ActionModel::pulls): pointing down, closing axis along d, fingertip-plane centre
/// on o's top face above its footprint centroid, pressing it (friction drags o along; the
/// kinematic executor moves o with the gripper). Its parts are the push's boxes, placed
/// elsewhere: a pull needs no room behind o, only above it and along its way.
geometry::Pose pull_start_pose(const ObjectModel& object, const geometry::Vec3& direction_W);

/// The closed gripper's pose at the start of a pull until graspable (ActionModel::
/// graspable_pulls): pointing down, fingertip-plane centre on o's top face, closing axis along
/// o's principal axis (its first push direction: the closed gripper's longer side along o's,
/// so that it overhangs o's footprint least), above o's footprint centroid moved along d by
/// min(h − b, f / 2) when that is positive, where h is the closed gripper's extent behind its
/// centre along −d, b and f o's back and front face distances from its centroid along d. So
/// the gripper does not overhang o's back face, where a taller neighbour may stand, while its
/// centre stays on o's top (halfway to the front face at most), where the executor finds o.
geometry::Pose graspable_pull_start_pose(const ObjectModel& object,
                                         const geometry::Vec3& direction_W,
                                         const scene::GripperParameters& gripper);

/// How far the gripper moves to push an object by length: length + push_gap.
double push_travel(double length, const scene::PlanningParameters& planning);

/// The largest s for which the footprint translated by s·direction_W stays inside the table's
/// rectangle (negative when a vertex is already outside and d moves it further out; +∞ when d
/// never reaches an edge).
double table_edge_limit(const std::vector<geometry::Vec2>& footprint,
                        const geometry::Vec3& direction_W, const scene::Table& table);

}  // namespace tabula::predicates
