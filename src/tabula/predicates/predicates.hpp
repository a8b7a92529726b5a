// tabula::predicates — the paper's relational facts computed from a scene's geometry.
//
// For every object o (index i = PDDL name "o<i>"):
// - its model: convex solid, footprint, top, and K horizontal push directions d1..dK (K of the
//   ActionModel, action_model.hpp; the paper's K = 4: the
//   footprint's principal axis a, −a, z × a, −(z × a); where the principal axis is ill-defined —
//   squares, circles, regular polygons: eigenvalues within 1% — the footprint edge closest to the
//   world x axis is used, so the choice is stable);
// - its grasp (with several grasp poses, its grasp candidates, grasp.hpp, each with its own
//   blockers; pushes still aim at the first, the paper's): from above, fingers across its
//   narrower horizontal side, fingertips
//   min(grasp_depth, height/2) below the top; ungraspable when wider than
//   opening − 2·width_margin across the fingers in every grasp orientation; the grasp's blockers
//   are the objects b the open gripper at the grasp pose meets or comes closer to than
//   grasp_clearance (the object o rests on is no blocker while the fingers stay above it);
// - on(a, b): a rests on b (a's bottom within contact tolerance of b's top, footprints overlap);
// - for each direction d, the push: closed gripper pointing down behind o (push_backoff +
//   push_gap behind the face), closing axis along d, fingertips push_tip_clearance above the
//   table or push_below_top below o's top if higher. One scan along the push distance s:
//   blockers(s) = objects met by o's swept solid or the gripper's swept solid over [0, s]; the
//   length L is the least s ≥ min_push at which o is graspable at its new place and clear of
//   every other object's grasp, ignoring blockers(s); block_push(b, o, d) for b in blockers(L).
//   L ≤ max_push and o stays on the table; otherwise the push is not offered and `reason` says
//   why. d_min = least clearance between the moving gripper and the non-blocking objects over
//   [0, L] (table excluded, ≥ 0), or +∞ when none comes closer than n = safe_distance (farther
//   clearances change no cost, so a far object never changes a push); cost = ⌈e^(k(n − d_min))⌉,
//   or 1 when d_min ≥ n. With ActionModel::graspable_pulls, the push along o's direction nearest
//   to the robot base may be the pull of the same rule (PushOption::pull; push.hpp,
//   graspable_pull_start_pose: the closed gripper on o's top drags it, so nothing behind o is
//   swept), where it is offered and meets fewer objects than the push.
// "Meets" is penetration deeper than planning.contact_tolerance (so sliding contact is free).
// Cost: every query (on, a grasp's blockers, a push's neighbours) visits only the objects whose
// bounds come within its reach, through a grid over x-y (geometry/spatial_grid.hpp), instead of
// all n: measured on boxes 0.5 m apart, 20,000 objects take 1.5 s and 400,000 take 45 s (not
// yet linear at that size; the cause is not known). A push scan has at most kMaxPushScanCandidates lengths (push.hpp):
// beyond, compute_predicates throws std::invalid_argument ("planning.max_push: …").
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "tabula/geometry/convex_solid.hpp"
#include "tabula/geometry/pose.hpp"
#include "tabula/predicates/action_model.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::predicates {

/// The paper's number of push directions (a state's own is objects[i].push_directions_W.size(),
/// SymbolicState::actions.push_directions).
inline constexpr int kPushDirections = kPaperPushDirections;
using Cost = std::int64_t;

/// One entry per push direction: a vector that, made empty, holds the paper's four (as the
/// fixed-size array it replaces did, so that a state built by hand and resized keeps four).
template <class T>
struct PerDirection : std::vector<T> {
  PerDirection() : std::vector<T>(kPaperPushDirections) {}
  explicit PerDirection(std::size_t directions) : std::vector<T>(directions) {}
  PerDirection(std::initializer_list<T> items) : std::vector<T>(items) {}
};

struct ObjectModel {
  std::string id;
  geometry::ConvexSolid solid;                 ///< world frame
  std::vector<geometry::Vec2> footprint;       ///< CCW, world xy
  double top_z = 0;
  double bottom_z = 0;
  PerDirection<geometry::Vec3> push_directions_W;  ///< K, unit, horizontal
};

struct GraspOption {
  bool graspable = false;         ///< fits between the fingers
  std::string reason;             ///< why not, when not graspable
  geometry::Pose X_WG = geometry::Pose::Identity();  ///< grasp pose (gripper frame G in W)
  double width = 0;               ///< object width across the fingers, metres
  std::vector<int> blockers;      ///< block_grasp(b, o), ascending
};

struct PushOption {
  bool offered = false;
  std::string reason;             ///< why not offered ("would leave the table", ...)
  geometry::Vec3 direction_W = geometry::Vec3::Zero();
  double length = 0;              ///< L, metres
  double d_min = 0;               ///< metres
  Cost cost = 1;
  geometry::Pose X_WG_start = geometry::Pose::Identity();  ///< gripper at the push start
  std::vector<int> blockers;      ///< block_push(b, o, d), ascending
  /// A pull until graspable (ActionModel::graspable_pulls): X_WG_start is push.hpp's
  /// pull_start_pose (on o's top), the gripper travels `length` (no gap) dragging o.
  bool pull = false;
};

/// A push that makes room (room_push.hpp): object `object` pushed along its direction
/// `direction` (or pulled: `pull`) by push.length, the least scan length at which it no longer
/// blocks grasp candidate `candidate` (0-based) of object `neighbour` (with
/// ActionModel::farther_room_pushes, possibly longer: the least from there at which it blocks no
/// new candidate). push.blockers is empty (only pushes that meet nothing are offered).
struct AsidePush {
  int object = -1;
  int direction = -1;
  int neighbour = -1;
  int candidate = -1;
  PushOption push;
  /// A pull (ActionModel::pulls, push.hpp pull_start_pose: push.X_WG_start on o's top) rather
  /// than a push: offered along o's directions towards the robot base (ActionModel::
  /// pull_directions), where no push aside with the same (object, direction, neighbour,
  /// candidate) is.
  bool pull = false;
};

/// One step of the search for pushes aside (room_push.hpp): for an object that may be pushed
/// aside, one of its directions and one grasp candidate of a neighbour that it blocks, the
/// least length of its push scan grid (push.hpp) at which it no longer blocks the candidate.
/// It depends on the object and the candidate's gripper only.
struct AsideScan {
  int object = -1;
  int direction = -1;
  int neighbour = -1;
  int candidate = -1;
  int clear_at = -1;  ///< index of that length in the scan grid (0-based), −1 if none
};

struct SymbolicState {
  std::vector<ObjectModel> objects;                         ///< index i is PDDL object o<i>
  std::vector<GraspOption> grasps;                          ///< per object
  std::vector<PerDirection<PushOption>> pushes;  ///< per object and direction (K each)
  /// Per object, its grasp candidates after grasps[i] (grasps[i] is candidate g1, the paper's
  /// grasp), with their blockers: empty with one grasp pose (ActionModel::GraspPoses::One) and
  /// for an object too wide to grasp. An object is grasp-blocked only when every candidate is.
  std::vector<std::vector<GraspOption>> more_grasps;
  std::vector<std::pair<int, int>> on;                      ///< (a, b): a rests on b, sorted
  ActionModel actions = ActionModel::paper();   ///< the model the facts are of
  /// Pushes that make room (empty unless actions.aside_pushes()), ascending by (object,
  /// direction, neighbour, candidate).
  std::vector<AsidePush> aside_pushes;
  /// What the search for pushes aside found (empty unless actions.aside_pushes()), ascending
  /// by (object, direction, neighbour, candidate): what update_predicates keeps of it.
  std::vector<AsideScan> aside_scans;

  int push_directions() const { return actions.push_directions; }
  /// How many grasp candidates object o has (≥ 1; candidate 0 is grasps[o]).
  int grasp_candidates(int o) const {
    const auto i = static_cast<std::size_t>(o);
    return 1 + (i < more_grasps.size() ? static_cast<int>(more_grasps[i].size()) : 0);
  }
  /// Candidate g (0-based, < grasp_candidates(o)) of object o.
  const GraspOption& grasp_candidate(int o, int g) const {
    const auto i = static_cast<std::size_t>(o);
    return g == 0 ? grasps[i] : more_grasps[i][static_cast<std::size_t>(g - 1)];
  }
  /// The most candidates of any object (1 with one grasp pose).
  int max_grasp_candidates() const {
    int most = 1;
    for (int o = 0; o < static_cast<int>(grasps.size()); ++o) {
      most = std::max(most, grasp_candidates(o));
    }
    return most;
  }
};

/// ⌈e^(k(n − d_min))⌉, or 1 when d_min ≥ n (the paper's push cost).
Cost push_cost(double d_min, const scene::PlanningParameters& parameters);

/// The dearest push: 2^31 − 1, the planner's largest action cost (planner/task.hpp), so that
/// every push cost the predicates give can be planned with. Scene loading keeps
/// cost_gain · safe_distance ≤ scene::kMaxCostExponent, so that no cost is clipped.
inline constexpr Cost kMaxPushCost = (Cost{1} << 31) - 1;

/// All facts of a scene under an action model (the paper's by default). Deterministic. Throws
/// std::invalid_argument when the model is not valid (validate()).
SymbolicState compute_predicates(const scene::Scene& scene,
                                 const ActionModel& actions = ActionModel::paper());

/// How much update_predicates computed again (the rest it kept from the previous state).
struct UpdateStatistics {
  int grasps_recomputed = 0;      ///< grasps whose blockers were all tested again
  int pushes_recomputed = 0;      ///< pushes scanned again
  int clearances_recomputed = 0;  ///< pushes kept except d_min (and cost), measured again
  bool from_scratch = false;      ///< nothing reused (parameters changed, order changed, ...)
  /// Scans for pushes aside (SymbolicState::aside_scans) searched again, and kept from the
  /// previous state; 0 when from_scratch or with no pushes aside in the model.
  int aside_searched = 0;
  int aside_kept = 0;
  /// Lengths at which a push aside was tested again (o there against the other grasps, its
  /// sweep against the objects), and whose answer was kept.
  int aside_lengths_tested = 0;
  int aside_lengths_kept = 0;
};

/// The facts of `scene`, reusing `previous` = compute_predicates(previous_scene) (or an earlier
/// update: the same) (objects matched by id; an object whose pose or shape differs, or that is
/// new or gone, is changed): only what a changed object can affect is recomputed. Equal to
/// compute_predicates(scene), bit for bit. A grasp of an unchanged object keeps its answers for
/// unchanged neighbours. A push of an unchanged object with unchanged stack partners is kept
/// when no changed object, as it was or as it is, obstructs one of the lengths its scan tested;
/// a changed object met at its length joins or leaves its blockers, and d_min is measured again
/// when a changed non-blocker comes within safe_distance of the gripper's path. Everything is
/// computed again when the table, gripper or planning parameters differ, an id repeats, or the
/// unchanged objects are not in the same relative order, or `actions` is not previous.actions.
/// Throws std::invalid_argument when `previous` does not have previous_scene's objects (by count
/// and id, in order).
SymbolicState update_predicates(const scene::Scene& scene, const scene::Scene& previous_scene,
                                const SymbolicState& previous, const ActionModel& actions,
                                UpdateStatistics* statistics = nullptr);
/// The same with the paper's model.
SymbolicState update_predicates(const scene::Scene& scene, const scene::Scene& previous_scene,
                                const SymbolicState& previous,
                                UpdateStatistics* statistics = nullptr);

}  // namespace tabula::predicates
