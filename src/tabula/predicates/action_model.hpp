// tabula::predicates — which actions the symbolic model offers: the paper's, or an extended
// model whose parts can be switched separately (so that the effect of each can be measured).
//
// The paper's model (ActionModel::paper()): one grasp per object, from above, across its narrow
// side, at the footprint centroid; K = 4 push directions (the principal axis a, −a, z × a,
// −(z × a)). With it every fact, cost and plan is exactly the one of the paper's model.
//
// Grasp poses (grasp.hpp, grasp_candidates_of): the paper's one, or with GraspPoses::All every
// candidate: across either principal axis where the width fits, at the centroid and at offsets
// of ±1/4 and ±1/3 of the object's extent along the fingers' depth axis (where the fingers still
// fit on the object), the paper's grasp first. With tilted_grasps, each vertical candidate is
// also offered pitched towards the robot base (grasp.hpp, kTiltAngles), after the vertical ones.
//
// Push directions, for K = push_directions: d1..d4 are the paper's four, in the paper's order;
// then the other angles of the K evenly spaced ones, θ_j = j·360°/K measured counter-clockwise
// from a, in opposite pairs (θ, θ + 180°) by increasing θ in (0°, 180°): for K = 8, d5 = 45°,
// d6 = 225°, d7 = 135°, d8 = 315°. K is a multiple of 4 (so that the paper's four are among the
// evenly spaced angles) in [kMinPushDirections, kMaxPushDirections]. Directions 2p and 2p + 1
// (0-based) are always opposite: they share the gripper's closing axis.
#pragma once

#include <string>
#include <vector>

#include "tabula/geometry/pose.hpp"

namespace tabula::predicates {

/// The paper's number of push directions.
inline constexpr int kPaperPushDirections = 4;
/// The extended model's default: the paper's four and the diagonals.
inline constexpr int kExtendedPushDirections = 8;
/// Bounds of ActionModel::push_directions: below 4 the paper's model is not contained; above 32
/// directions are less than 11.25° apart, finer than the push-length scan resolves on a table
/// (and the grounded task grows linearly in K).
inline constexpr int kMinPushDirections = 4;
inline constexpr int kMaxPushDirections = 32;

/// Which grasp poses an object offers.
enum class GraspPoses {
  One,  ///< the paper's: across the narrow side, at the footprint centroid
  All,  ///< every candidate of the rule above
};

/// The directions pulls that make room are tried along (ActionModel::pull_directions).
enum class PullDirections {
  Nearest,  ///< the push direction nearest to the robot base
  Towards,  ///< every push direction with a component towards the robot base
  /// Every push direction: a drag from the top needs no room behind o, so it also opens a pair
  /// pressed together with no room towards the robot (at the table's near edge, where a push
  /// behind either meets the other and the robot cannot reach behind them).
  All,
};

struct ActionModel {
  /// K: push directions per object (a multiple of 4 in [4, 32]).
  int push_directions = kExtendedPushDirections;
  GraspPoses grasp_poses = GraspPoses::All;
  /// Tilted grasp candidates (grasp.hpp, tilted_pose): the approach pitched towards the robot
  /// base, to reach objects beyond a vertical grasp's reach.
  bool tilted_grasps = true;
  /// Pushes that make room (room_push.hpp): o pushed aside by the least length that frees one
  /// grasp candidate of a neighbour it blocks. Only with several_grasps() (they are actions of
  /// the extended domain); ignored otherwise.
  bool room_pushes = true;
  /// Pulls that make room (room_push.hpp): o dragged towards the robot base by the closed
  /// gripper pressing on its top (push.hpp, pull_start_pose), along the push direction nearest
  /// to the base, by the least length that frees a neighbour's grasp candidate. A pull needs no
  /// room beside o, which a push in dense clutter lacks. Only with room_pushes.
  bool pulls = true;
  /// Which of o's push directions a pull that makes room is tried along. Towards: in a tight
  /// cluster (three objects in a triangle) the nearest direction of each is often blocked by
  /// another while a direction beside it is free; at 20 objects × 50 tables it took the tables
  /// cleared from 39 to 47 (objects 94.9 % → 99.6 %), at 10 × 100 from 98 to 100.
  PullDirections pull_directions = PullDirections::Towards;
  /// Pushes (and pulls) that make room whose least length leaves o blocking a grasp candidate
  /// it did not block go on along the scan grid to the least length at which it blocks none
  /// (room_push.hpp), instead of not being offered: in rows, o's first free place is often
  /// beside a neighbour's fingers. Only with room_pushes. Off even in extended(): at 10
  /// objects × 100 it removed no more objects and made decisions about 1.8× slower.
  bool farther_room_pushes = false;
  /// Pulls until graspable (the paper's pull, push.hpp graspable_pull_start_pose): along o's
  /// push direction nearest to the robot base (the largest component towards it, > 0), the push
  /// of the paper's rule ("until graspable": o isolated, every block fact of o deleted) is made
  /// with the closed gripper on o's top dragging it instead of behind o, when that pull is
  /// offered and has fewer blockers than the push, or the push is not offered
  /// (PushOption::pull). A pull needs no room behind o, where in dense clutter a neighbour is.
  /// It is the domain's push action (the same facts); pushes[o][k] holds it.
  bool graspable_pulls = true;
  /// A pull (either kind) drags o from its top; it tips o over its leading bottom edge instead
  /// of sliding it when o's height exceeds this many times its extent along the pull
  /// (1/(2 μ), μ = 0.4, the MuJoCo world's table: sim/mujoco). Such a pull is not offered when
  /// o, lying on the side it tips to, would be wider than any grasp fits (push.cpp,
  /// pull_tips_into_ungraspable): in MuJoCo tall boxes pulled so ended ungraspable (bench seeds
  /// 123, 133, 161). Refusing every pull that would tip lost 7 of 100 tables in both executors.
  double pull_height_ratio = 1.25;

  /// The paper's model, bit for bit.
  static ActionModel paper() {
    ActionModel model;
    model.push_directions = kPaperPushDirections;
    model.grasp_poses = GraspPoses::One;
    model.tilted_grasps = false;
    model.room_pushes = false;
    model.pulls = false;
    model.graspable_pulls = false;
    return model;
  }
  /// The extended model with every part on (the CLI's default).
  static ActionModel extended() { return ActionModel{}; }

  /// Whether objects may have more than one grasp candidate: the facts are then those of the
  /// extended domain (data/pddl/table-clearing-extended.pddl), with a gpose per grasp.
  bool several_grasps() const { return grasp_poses != GraspPoses::One || tilted_grasps; }

  /// Whether the facts include pushes that make room (SymbolicState::aside_pushes).
  bool aside_pushes() const { return room_pushes && several_grasps(); }

  bool operator==(const ActionModel&) const = default;
};

/// "" when the model is valid, else what is wrong ("push directions: 6 is not a multiple of 4
/// in [4, 32]").
std::string validate(const ActionModel& model);

/// The K unit horizontal push directions of the rule above for principal axis a (unit, in the
/// table plane).
std::vector<geometry::Vec3> push_directions_for(const geometry::Vec2& a, int k);

}  // namespace tabula::predicates
