// tabula::reachability — can the arm do an action? The IK of its waypoints, as a controller would
// move through them (Algorithm 1 checks this lazily, for the first action of a plan only).
//
// A grasp is reachable when the approach pose (grasp_approach back along the gripper's z), the
// grasp pose and the lift pose (grasp_lift straight up in W) have IK solutions, each seeded from
// the one before (the first from the arm's home). A push is reachable when the pose push_above
// above its start, the start, the points every push_step along the straight push line, its end,
// the pose push_above above the end, and then the grasp at the object's new place (its grasp
// pose moved by the push; skipped for an object too wide to grasp) are. Along the push line
// consecutive solutions may differ by at most max_joint_step per joint (a straight push is not
// executed through a reconfiguration; a line point whose IK lands in another configuration
// fails the push in that orientation). Both orientations of the parallel gripper (the poses
// turned by π about the gripper's z) are tried for each part, the plan's own first; when the
// grasp after a push fails in both, the push's other orientation is not tried with it again
// (IK's restarts make the seed rarely decisive).
//
// Poses of the gripper frame G in W (predicates/gripper.hpp); the arm's tool frame T is G, its
// base B at X_WB (kinematics/robot_model.hpp). Joint vectors in the robot's chain order.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "tabula/geometry/pose.hpp"
#include "tabula/kinematics/inverse_kinematics.hpp"
#include "tabula/predicates/predicates.hpp"

namespace tabula::reachability {

struct ReachabilityParameters {
  double grasp_approach = 0.10;  ///< m, approach pose back along the gripper's z
  double grasp_lift = 0.30;      ///< m, lift straight up after the grasp
  double push_above = 0.20;      ///< m, poses above the push start and end
  double push_step = 0.01;       ///< m, spacing of the checked points along the push line
  double max_joint_step = 0.5;   ///< rad, largest joint change between two push-line points
  /// m, how far the gripper travels beyond the push length: an executor pushes
  /// predicates::push_travel(L) = L + planning.push_gap from the push start (the gripper starts
  /// push_gap short of the object), so the checked line ends there. The clearing loop sets it
  /// from the scene's planning.push_gap; 0: the line ends at L.
  double push_gap = 0;
};

/// One pose of an action with the joint vector that reaches it.
struct Waypoint {
  std::string label;  ///< "approach", "grasp", "lift", "above start", "push 0.030", ...
  geometry::Pose X_WG = geometry::Pose::Identity();
  kinematics::JointVector q;
};

struct ActionReachability {
  bool reachable = false;
  std::string reason;               ///< the first pose without IK, when not reachable
  /// The joint path, when reachable: the action's own waypoints first (action_waypoints of
  /// them: what a controller executes), then, for a push, the grasp that follows (checked only).
  std::vector<Waypoint> waypoints;
  std::size_t action_waypoints = 0;
  bool flipped = false;             ///< reached with the gripper turned by π
  int ik_solves = 0;                ///< IK calls this check made
  double ik_ms = 0;                 ///< their time
};

/// Checks actions with IK and caches the results by the action's geometry (the object, its
/// poses, the push length): a result is kept across steps while the object has not moved.
class ReachabilityChecker {
 public:
  ReachabilityChecker(kinematics::RobotModel robot, geometry::Pose X_WB,
                      ReachabilityParameters parameters = {}, kinematics::IkOptions ik = {});

  /// Grasp of object o of `state` (its GraspOption, graspable or not).
  const ActionReachability& grasp(const predicates::SymbolicState& state, int o);
  /// Grasp candidate g of object o (SymbolicState::grasp_candidate; g = 0 is grasp()).
  const ActionReachability& grasp(const predicates::SymbolicState& state, int o, int g);
  /// Push of object o along direction k (an offered PushOption), with the grasp that follows.
  const ActionReachability& push(const predicates::SymbolicState& state, int o, int k);
  /// Push that makes room `aside` (an index into state.aside_pushes): the push of its length,
  /// without a following grasp (the neighbour's grasp it frees is checked as its own action).
  /// A pull starts on the object's top (its push.X_WG_start) and its line has no push_gap.
  const ActionReachability& push_aside(const predicates::SymbolicState& state, int aside);
  /// The cached result for this action and geometry, or nullptr when it was never checked.
  const ActionReachability* cached_grasp(const predicates::SymbolicState& state, int o) const;
  const ActionReachability* cached_grasp(const predicates::SymbolicState& state, int o,
                                         int g) const;
  const ActionReachability* cached_push(const predicates::SymbolicState& state, int o,
                                        int k) const;

  /// What the cache is keyed by: the object's id, −1 for its grasp or the push direction, and
  /// the geometry the check depends on (exact doubles).
  using ActionKey = std::tuple<std::string, int, std::vector<double>>;
  static ActionKey grasp_key(const predicates::SymbolicState& state, int o);
  /// A candidate's key: its pose tells it apart (the same pose is the same check).
  static ActionKey grasp_key(const predicates::SymbolicState& state, int o, int g);
  static ActionKey push_key(const predicates::SymbolicState& state, int o, int k);
  /// A push aside's key: kAsideKey in place of the direction, then its start, direction and
  /// length (the same push of the same object is the same check, whatever it frees).
  static ActionKey aside_key(const predicates::SymbolicState& state, int aside);
  const ActionReachability* cached_push_aside(const predicates::SymbolicState& state,
                                              int aside) const;
  /// The key's action index for a push aside (grasps are −1, pushes their direction ≥ 0).
  static constexpr int kAsideKey = -2;

  struct Counters {
    std::uint64_t checks = 0;      ///< actions checked with IK (cache misses)
    std::uint64_t cache_hits = 0;  ///< actions answered from the cache
    std::uint64_t ik_solves = 0;
    double ik_ms = 0;
  };
  const Counters& counters() const { return counters_; }
  const kinematics::RobotModel& robot() const { return solver_.robot(); }
  const ReachabilityParameters& parameters() const { return parameters_; }

 private:
  using Key = ActionKey;
  struct Leg;  // poses to pass through, in order
  /// Approach, grasp and lift poses of a grasp at X_WG.
  static Leg grasp_leg(const geometry::Pose& X_WG, const ReachabilityParameters& parameters);
  /// Above the start, the straight push line of `length` along d, the end and above it.
  static Leg push_leg(const geometry::Pose& X_WG_start, const geometry::Vec3& d, double length,
                      const ReachabilityParameters& parameters);
  /// Joint path through the legs, each leg tried in both gripper orientations.
  ActionReachability check_legs(const std::vector<Leg>& legs);
  const ActionReachability& remember(Key key, ActionReachability result);

  kinematics::IkSolver solver_;
  geometry::Pose X_BW_;
  ReachabilityParameters parameters_;
  std::map<Key, ActionReachability> cache_;
  Counters counters_;
};

}  // namespace tabula::reachability
