#include "tabula/reachability/action_reachability.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <utility>

namespace tabula::reachability {

namespace {

using geometry::Pose;
using geometry::Vec3;

/// The same gripper pose turned by π about its own z (a parallel gripper's twin).
Pose flipped(const Pose& X_WG) {
  Pose X = X_WG;
  X.linear() = X_WG.linear() * Eigen::AngleAxisd(M_PI, Vec3::UnitZ()).toRotationMatrix();
  return X;
}

Pose raised(const Pose& X_WG, double height) {
  Pose X = X_WG;
  X.pretranslate(Vec3(0, 0, height));
  return X;
}

Pose moved(const Pose& X_WG, const Vec3& v_W) {
  Pose X = X_WG;
  X.pretranslate(v_W);
  return X;
}

std::string push_label(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "push %.3f", s);
  return text;
}

void append_pose(std::vector<double>& key, const Pose& X) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) key.push_back(X.matrix()(r, c));
  }
}

}  // namespace

struct ReachabilityChecker::Leg {
  std::vector<std::string> labels;
  std::vector<Pose> poses;  ///< X_WG, in the plan's orientation
  /// Consecutive solutions from straight_from to straight_to (inclusive) must stay within
  /// max_joint_step of each other; -1: no such part.
  int straight_from = -1;
  int straight_to = -1;
};

ReachabilityChecker::ReachabilityChecker(kinematics::RobotModel robot, geometry::Pose X_WB,
                                         ReachabilityParameters parameters,
                                         kinematics::IkOptions ik)
    : solver_(std::move(robot), ik), X_BW_(X_WB.inverse()), parameters_(parameters) {}

ActionReachability ReachabilityChecker::check_legs(const std::vector<Leg>& legs) {
  ActionReachability result;
  std::string deepest_reason;
  int deepest = -1;  // waypoints reached by the best failed attempt
  std::vector<Waypoint> path;

  // Depth-first over the orientation of each leg, each seeded from the end of the one before.
  const auto solve_leg = [&](const Leg& leg, bool flip, const kinematics::JointVector& seed,
                             std::vector<Waypoint>& out) -> bool {
    kinematics::JointVector q = seed;
    for (std::size_t i = 0; i < leg.poses.size(); ++i) {
      const Pose X_WG = flip ? flipped(leg.poses[i]) : leg.poses[i];
      const auto start = std::chrono::steady_clock::now();
      const kinematics::IkResult ik = solver_.solve(X_BW_ * X_WG, q);
      result.ik_ms +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      ++result.ik_solves;
      const int reached = static_cast<int>(path.size() + out.size());
      if (!ik.found()) {
        if (reached > deepest) {
          deepest = reached;
          deepest_reason = "no IK solution for the " + leg.labels[i] + " pose";
        }
        return false;
      }
      const int index = static_cast<int>(i);
      if (index > leg.straight_from && index <= leg.straight_to &&
          (ik.q - q).cwiseAbs().maxCoeff() > parameters_.max_joint_step) {
        if (reached > deepest) {
          deepest = reached;
          deepest_reason = "the straight push needs a reconfiguration at the " + leg.labels[i] +
                           " pose";
        }
        return false;
      }
      q = ik.q;
      out.push_back({leg.labels[i], X_WG, q});
    }
    return true;
  };
  // A later leg (the grasp after a push) that fails in both orientations is not tried again from
  // the other orientation of the leg before it: with IK's restarts, the seed rarely decides.
  bool later_leg_failed = false;
  const std::function<bool(std::size_t, const kinematics::JointVector&)> search =
      [&](std::size_t l, const kinematics::JointVector& seed) -> bool {
    if (l == legs.size()) return true;
    for (const bool flip : {false, true}) {
      std::vector<Waypoint> out;
      if (solve_leg(legs[l], flip, seed, out)) {
        const std::size_t size = path.size();
        path.insert(path.end(), out.begin(), out.end());
        if (l == 0) result.flipped = flip;
        if (search(l + 1, path.back().q)) return true;
        path.resize(size);
        if (later_leg_failed) return false;
      }
    }
    if (l > 0) later_leg_failed = true;
    return false;
  };
  result.reachable = search(0, solver_.robot().home());
  if (result.reachable) {
    result.action_waypoints = legs.front().poses.size();
    result.waypoints = std::move(path);
  } else {
    result.reason = deepest_reason + " (either gripper orientation)";
  }
  counters_.checks += 1;
  counters_.ik_solves += result.ik_solves;
  counters_.ik_ms += result.ik_ms;
  return result;
}

const ActionReachability& ReachabilityChecker::remember(Key key, ActionReachability result) {
  return cache_.insert_or_assign(std::move(key), std::move(result)).first->second;
}

namespace {

std::vector<double> grasp_geometry(const predicates::GraspOption& grasp) {
  std::vector<double> key;
  append_pose(key, grasp.X_WG);
  return key;
}

std::vector<double> push_geometry(const predicates::SymbolicState& state, int o, int k) {
  const predicates::PushOption& push = state.pushes[o][k];
  std::vector<double> key;
  append_pose(key, push.X_WG_start);
  key.insert(key.end(), {push.direction_W.x(), push.direction_W.y(), push.direction_W.z(),
                         push.length, state.grasps[o].graspable ? 1.0 : 0.0});
  append_pose(key, state.grasps[o].X_WG);
  return key;
}

}  // namespace

ReachabilityChecker::ActionKey ReachabilityChecker::grasp_key(
    const predicates::SymbolicState& state, int o) {
  return {state.objects[o].id, -1, grasp_geometry(state.grasps[o])};
}

ReachabilityChecker::ActionKey ReachabilityChecker::grasp_key(
    const predicates::SymbolicState& state, int o, int g) {
  return {state.objects[o].id, -1, grasp_geometry(state.grasp_candidate(o, g))};
}

ReachabilityChecker::ActionKey ReachabilityChecker::push_key(
    const predicates::SymbolicState& state, int o, int k) {
  return {state.objects[o].id, k, push_geometry(state, o, k)};
}

const ActionReachability* ReachabilityChecker::cached_grasp(const predicates::SymbolicState& state,
                                                            int o) const {
  const auto it = cache_.find(grasp_key(state, o));
  return it == cache_.end() ? nullptr : &it->second;
}

const ActionReachability* ReachabilityChecker::cached_grasp(const predicates::SymbolicState& state,
                                                            int o, int g) const {
  const auto it = cache_.find(grasp_key(state, o, g));
  return it == cache_.end() ? nullptr : &it->second;
}

const ActionReachability* ReachabilityChecker::cached_push(const predicates::SymbolicState& state,
                                                           int o, int k) const {
  const auto it = cache_.find(push_key(state, o, k));
  return it == cache_.end() ? nullptr : &it->second;
}

ReachabilityChecker::Leg ReachabilityChecker::grasp_leg(const Pose& X_WG,
                                                        const ReachabilityParameters& parameters) {
  Leg leg;
  Pose approach = X_WG;
  approach.translate(Vec3(0, 0, -parameters.grasp_approach));  // back along the gripper's z
  leg.labels = {"approach", "grasp", "lift"};
  leg.poses = {approach, X_WG, raised(X_WG, parameters.grasp_lift)};
  return leg;
}

const ActionReachability& ReachabilityChecker::grasp(const predicates::SymbolicState& state,
                                                     int o) {
  if (const ActionReachability* hit = cached_grasp(state, o)) {
    ++counters_.cache_hits;
    return *hit;
  }
  const predicates::GraspOption& option = state.grasps[o];
  return remember(grasp_key(state, o), check_legs({grasp_leg(option.X_WG, parameters_)}));
}

const ActionReachability& ReachabilityChecker::grasp(const predicates::SymbolicState& state,
                                                     int o, int g) {
  if (const ActionReachability* hit = cached_grasp(state, o, g)) {
    ++counters_.cache_hits;
    return *hit;
  }
  const predicates::GraspOption& option = state.grasp_candidate(o, g);
  return remember(grasp_key(state, o, g), check_legs({grasp_leg(option.X_WG, parameters_)}));
}

const ActionReachability& ReachabilityChecker::push(const predicates::SymbolicState& state, int o,
                                                    int k) {
  if (const ActionReachability* hit = cached_push(state, o, k)) {
    ++counters_.cache_hits;
    return *hit;
  }
  const predicates::PushOption& option = state.pushes[o][k];
  const Vec3 d = option.direction_W.normalized();
  // A pull's gripper starts on the object and moves with it: no gap to close first.
  ReachabilityParameters parameters = parameters_;
  if (option.pull) parameters.push_gap = 0;
  std::vector<Leg> legs = {push_leg(option.X_WG_start, d, option.length, parameters)};
  if (state.grasps[o].graspable) {
    Leg after = grasp_leg(moved(state.grasps[o].X_WG, d * option.length), parameters_);
    for (std::string& label : after.labels) label = "following " + label;
    legs.push_back(std::move(after));
  }
  return remember(push_key(state, o, k), check_legs(legs));
}

ReachabilityChecker::Leg ReachabilityChecker::push_leg(const Pose& X_WG_start, const Vec3& d,
                                                       double length,
                                                       const ReachabilityParameters& parameters) {
  Leg push;
  push.labels = {"above start", "push start"};
  push.poses = {raised(X_WG_start, parameters.push_above), X_WG_start};
  push.straight_from = 1;
  // The whole travel of the gripper: the length, and the gap it starts short of the object.
  const double travel = length + std::max(0.0, parameters.push_gap);
  for (int i = 1; i * parameters.push_step < travel - parameters.push_step / 2; ++i) {
    const double s = i * parameters.push_step;
    push.labels.push_back(push_label(s));
    push.poses.push_back(moved(X_WG_start, d * s));
  }
  const Pose end = moved(X_WG_start, d * travel);
  push.labels.insert(push.labels.end(), {"push end", "above end"});
  push.poses.insert(push.poses.end(), {end, raised(end, parameters.push_above)});
  push.straight_to = static_cast<int>(push.poses.size()) - 2;
  return push;
}

ReachabilityChecker::ActionKey ReachabilityChecker::aside_key(
    const predicates::SymbolicState& state, int aside) {
  const predicates::AsidePush& a = state.aside_pushes[static_cast<std::size_t>(aside)];
  std::vector<double> key;
  append_pose(key, a.push.X_WG_start);
  key.insert(key.end(), {a.push.direction_W.x(), a.push.direction_W.y(), a.push.direction_W.z(),
                         a.push.length});
  return {state.objects[static_cast<std::size_t>(a.object)].id, kAsideKey, key};
}

const ActionReachability* ReachabilityChecker::cached_push_aside(
    const predicates::SymbolicState& state, int aside) const {
  const auto it = cache_.find(aside_key(state, aside));
  return it == cache_.end() ? nullptr : &it->second;
}

const ActionReachability& ReachabilityChecker::push_aside(const predicates::SymbolicState& state,
                                                          int aside) {
  if (const ActionReachability* hit = cached_push_aside(state, aside)) {
    ++counters_.cache_hits;
    return *hit;
  }
  const predicates::AsidePush& chosen = state.aside_pushes[static_cast<std::size_t>(aside)];
  const predicates::PushOption& option = chosen.push;
  // A pull's gripper starts on the object and moves with it: no gap to close first.
  ReachabilityParameters parameters = parameters_;
  if (chosen.pull) parameters.push_gap = 0;
  return remember(aside_key(state, aside),
                  check_legs({push_leg(option.X_WG_start, option.direction_W.normalized(),
                                       option.length, parameters)}));
}

}  // namespace tabula::reachability
