#include "tabula/sim/mujoco/mujoco_executor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "tabula/kinematics/robot_model.hpp"
#include "tabula/predicates/grasp.hpp"
#include "tabula/predicates/gripper.hpp"
#include "tabula/predicates/object_model.hpp"
#include "tabula/predicates/push.hpp"
#include "tabula/sim/action_target.hpp"

namespace tabula::sim {

namespace {

using geometry::Pose;
using geometry::Vec3;

/// How far the hand turns per second in a move (rad/s): a wrist's pace; the time of a move is
/// the longer of its translation and its rotation.
constexpr double kTurnRate = 2.0;
/// Moves shorter than this (m, and rad) are not made.
constexpr double kNoMove = 1e-6;
/// The world's speed is looked at every this many steps while settling (it changes slowly).
constexpr int kSettleCheckSteps = 10;
/// A grasped object counts as lifted when it rose by this much (m) during the lift.
constexpr double kLiftedRise = 0.05;
/// An object whose centre is this far below the table top (m) and not in the bin fell off.
constexpr double kBelowTable = 0.01;
/// The hand's first pose: this high above the table top (m), over the table's robot-side edge.
constexpr double kStartHeight = 0.4;
/// After opening over the bin, the hand rises this much (m) before the next action.
constexpr double kRetreat = 0.10;
/// The press controller of a pull (an admittance, as an arm's force control would be): the hand
/// moves down at (force wanted − force felt) / kPressDamping. The hand's weld and the contact
/// together are about 7·10³ N/m stiff, so the force settles in kPressDamping / 7·10³ ≈ 0.07 s
/// (and a step changes it by 3 % of its error: far from unstable).
constexpr double kPressDamping = 500;  // N·s/m
/// The hand goes at most this far below its nominal pose while pressing (m): an object that is
/// not under it (it slipped away) is not chased into the table. It never rises above the
/// nominal pose (the one the IK checked): letting it yield upwards lost the grip at the drag's
/// start (a 0.25 kg box came 3.6 cm short of 10 cm). So the force exceeds the controller's only
/// when the object pushes up into the fingers: a tall box pulled along its narrow side
/// (height > width / (2 · table_friction)) tips and wedges its rear edge against them (180 N
/// seen); it does not slide, is reported unmoved, and the loop replans.
constexpr double kMaxPressDepth = 0.02;
/// Before dragging, the fingers press this long on the top (s, about four of the controller's
/// time constants), so that the drag starts with the force reached.
constexpr double kPressTime = 0.3;
/// Gravity (m/s²) for an object's weight.
constexpr double kGravity = 9.81;

std::string metres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m", m);
  return text;
}

std::string degrees(double rad) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f°", rad * 180 / M_PI);
  return text;
}

/// Where a pull's closed gripper comes down: the command's X_WG_push_start, the pose the
/// predicates chose and the IK checked (a pull aside's pull_start_pose, a pull until graspable's
/// graspable_pull_start_pose); a command that leaves it at the identity gets pull_start_pose.
Pose pull_start(const ActionCommand& action, const predicates::ObjectModel& model, const Vec3& d) {
  if (!action.X_WG_push_start.isApprox(Pose::Identity())) return action.X_WG_push_start;
  return predicates::pull_start_pose(model, d);
}

/// How far the gripper moves along a push (push_length + push_gap) or a pull (it moves with
/// the object from the start: push_length).
double travel_of(const ActionCommand& action, const scene::PlanningParameters& planning) {
  return action.pull ? action.push_length
                     : predicates::push_travel(action.push_length, planning);
}

double turn_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

Pose raised(const Pose& X, double dz) {
  Pose Y = X;
  Y.translation().z() += dz;
  return Y;
}

}  // namespace

MujocoExecutor::MujocoExecutor(scene::Scene world, MujocoOptions options)
    : scene_(std::move(world)), options_(options), on_table_(scene_.objects.size(), true) {
  const Vec3 p_T(-scene_.table.size.x() / 2, 0, kStartHeight);
  const Vec3 p_W = scene_.table.X_WT * p_T;
  const Pose X_WG = predicates::pointing_down_pose(p_W, scene_.table.X_WT.linear() * Vec3::UnitY());
  world_ = std::make_unique<MujocoWorld>(scene_, options_.physics, X_WG);
  settle();
  // An object that fell off while the world came to rest is lost before the first action: not
  // observed, and counted with fell_off().
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    const int k = static_cast<int>(i);
    if (world_->object_pose(k).translation().z() < scene_.table.top_z() - kBelowTable) {
      on_table_[i] = false;
      fell_off_.push_back(scene_.objects[i].id);
      world_->park(k);
    }
  }
}

MujocoExecutor::~MujocoExecutor() = default;

scene::Scene MujocoExecutor::observe() {
  scene::Scene now = scene_;
  now.objects.clear();
  now.notes.clear();
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    if (!on_table_[i]) continue;
    scene::SceneObject object = scene_.objects[i];
    object.X_WO = world_->object_pose(static_cast<int>(i));
    now.objects.push_back(std::move(object));
  }
  return now;
}

int MujocoExecutor::index_of(const std::string& id) const {
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    if (on_table_[i] && scene_.objects[i].id == id) return static_cast<int>(i);
  }
  throw std::invalid_argument("no object '" + id + "' in the world");
}

double MujocoExecutor::safe_height() const {
  double top = scene_.table.top_z();
  for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
    if (!on_table_[i]) continue;
    scene::SceneObject object = scene_.objects[i];
    object.X_WO = world_->object_pose(static_cast<int>(i));
    top = std::max(top, scene::solid_of(object).max_z());
  }
  return top + options_.safe_clearance;
}

void MujocoExecutor::move_to(const Pose& X_WG, double speed) {
  const Pose from = world_->hand();
  const double distance = (X_WG.translation() - from.translation()).norm();
  const double turn = turn_between(from.linear(), X_WG.linear());
  if (distance < kNoMove && turn < kNoMove) return;
  const double dt = options_.physics.timestep;
  const double duration = std::max(distance / speed, turn / kTurnRate);
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / dt)));
  const Eigen::Quaterniond q0(from.linear());
  const Eigen::Quaterniond q1(X_WG.linear());
  for (int k = 1; k <= steps; ++k) {
    // A smooth start and stop (cosine profile): no jerk that would shake a grasped object loose.
    const double s = (1 - std::cos(M_PI * k / steps)) / 2;
    Pose X = Pose::Identity();
    X.translation() = from.translation() + s * (X_WG.translation() - from.translation());
    X.linear() = q0.slerp(s, q1).toRotationMatrix();
    world_->set_hand(X);
    world_->step(1);
  }
}

void MujocoExecutor::free_move_to(const Pose& X_WG) {
  const Pose from = world_->hand();
  const double h = std::max({safe_height(), from.translation().z(), X_WG.translation().z()});
  Pose up = from;
  up.translation().z() = h;
  move_to(up, options_.free_speed);
  Pose over = X_WG;
  over.translation().z() = h;
  move_to(over, options_.free_speed);
  move_to(X_WG, options_.free_speed);
}

void MujocoExecutor::press_step(const Pose& X_WG, int o, double force) {
  const double felt = world_->hand_press_force(o);
  press_offset_ = std::clamp(
      press_offset_ - (force - felt) / kPressDamping * options_.physics.timestep,
      -kMaxPressDepth, 0.0);
  world_->set_hand(raised(X_WG, press_offset_));
  world_->step(1);
}

void MujocoExecutor::pressing_move_to(const Pose& X_WG, double speed, int o, double force) {
  const Pose from = raised(world_->hand(), -press_offset_);  // the nominal pose now
  const double distance = (X_WG.translation() - from.translation()).norm();
  const double turn = turn_between(from.linear(), X_WG.linear());
  const double dt = options_.physics.timestep;
  const double duration = std::max(distance / speed, turn / kTurnRate);
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / dt)));
  const Eigen::Quaterniond q0(from.linear());
  const Eigen::Quaterniond q1(X_WG.linear());
  for (int k = 1; k <= steps; ++k) {
    const double s = (1 - std::cos(M_PI * k / steps)) / 2;  // as move_to
    Pose X = Pose::Identity();
    X.translation() = from.translation() + s * (X_WG.translation() - from.translation());
    X.linear() = q0.slerp(s, q1).toRotationMatrix();
    press_step(X, o, force);
  }
}

void MujocoExecutor::wait(double seconds) {
  world_->step(std::max(0, static_cast<int>(std::ceil(seconds / options_.physics.timestep))));
}

void MujocoExecutor::settle() {
  wait(options_.min_settle_time);
  const double end = world_->time() + options_.max_settle_time;
  while (world_->time() < end && world_->max_object_speed() > options_.rest_speed) {
    world_->step(kSettleCheckSteps);
  }
}

std::vector<ToolWaypoint> MujocoExecutor::tool_waypoints(const ActionCommand& action) {
  if (!action.tool_waypoints.empty()) return action.tool_waypoints;
  const bool grasp = action.kind == ActionKind::Grasp;
  std::vector<ToolWaypoint> path;
  if (!action.joint_waypoints.empty()) {
    if (robot_ == nullptr) {
      robot_ = std::make_unique<kinematics::RobotModel>(kinematics::load_robot(scene_.robot.model));
    }
    const std::size_t n = action.joint_waypoints.size();
    for (std::size_t k = 0; k < n; ++k) {
      ToolWaypoint w;
      w.X_WG = scene_.robot.X_WB * kinematics::forward_kinematics(*robot_, action.joint_waypoints[k]);
      if (k == 0) {
        w.label = grasp ? "approach" : "above start";
        w.phase = Phase::Approach;
      } else if (k + 1 == n) {
        w.label = grasp ? "lift" : "above end";
        w.phase = Phase::Lift;
      } else if (grasp) {
        w.label = "grasp";
        w.phase = Phase::Close;
      } else {
        w.label = k == 1 ? "start" : k + 2 == n ? "end" : "push";
        w.phase = Phase::Contact;
      }
      path.push_back(std::move(w));
    }
    return path;
  }
  // From the geometry, as the predicates and the reachability check define the poses.
  const int o = index_of(action.object_id);
  scene::SceneObject object = scene_.objects[o];
  object.X_WO = world_->object_pose(o);
  const predicates::ObjectModel model = predicates::make_object_model(object);
  if (grasp) {
    const Pose X_WG = predicates::grasp_of(model, scene_.gripper, scene_.planning).X_WG;
    Pose approach = X_WG;
    approach.translation() -= options_.grasp_approach * X_WG.linear().col(2);
    path.push_back({"approach", approach, Phase::Approach});
    path.push_back({"grasp", X_WG, Phase::Close});
    path.push_back({"lift", raised(X_WG, options_.grasp_lift), Phase::Lift});
  } else {
    const Vec3 d = action.push_direction_W.normalized();
    const Pose start =
        action.pull ? pull_start(action, model, d)
                    : predicates::push_start_pose(model, d, scene_.table.top_z(), scene_.planning);
    Pose end = start;
    end.translation() += travel_of(action, scene_.planning) * d;
    path.push_back({"above start", raised(start, options_.push_above), Phase::Approach});
    path.push_back({"start", start, Phase::Contact});
    path.push_back({"end", end, Phase::Contact});
    path.push_back({"above end", raised(end, options_.push_above), Phase::Lift});
  }
  return path;
}

ExecutionOutcome MujocoExecutor::execute(const ActionCommand& action) {
  if (action.by_geometry) {
    // The physics acts on whatever is there (the joint path reaches the perceived poses); the
    // world object at those poses names the outcome (sim/action_target.hpp).
    const scene::Scene world = observe();
    const int target = action.kind == ActionKind::Grasp ? grasp_target(world, action.X_WG_grasp)
                       : action.pull ? grasp_target(world, action.X_WG_push_start)  // under it
                                     : push_contact(world, action).object;
    if (target < 0) {
      ExecutionOutcome nothing;
      const char* kind = action.kind == ActionKind::Grasp ? "grasp"
                         : action.pull                       ? "pull"
                                                             : "push";
      nothing.events.push_back(std::string("the ") + kind + " of " + action.object_id +
                               " met nothing");
      return nothing;
    }
    ActionCommand in_world = action;
    in_world.by_geometry = false;
    in_world.object_id = world.objects[static_cast<std::size_t>(target)].id;
    return execute(in_world);
  }
  const int o = index_of(action.object_id);
  const bool grasp = action.kind == ActionKind::Grasp;
  const std::vector<ToolWaypoint> path = tool_waypoints(action);
  if (path.size() < (grasp ? 3u : 4u)) {
    throw std::invalid_argument(std::string(grasp ? "grasp" : "push") + " of '" +
                                action.object_id + "': " + std::to_string(path.size()) +
                                " tool waypoints, at least " + (grasp ? "3" : "4") + " needed");
  }
  const double t0 = world_->time();
  const int n = static_cast<int>(scene_.objects.size());
  std::vector<Pose> before(n);
  for (int i = 0; i < n; ++i) before[i] = world_->object_pose(i);
  const scene::GripperParameters& g = scene_.gripper;
  const double opening = action.gripper_opening > 0 ? action.gripper_opening : g.opening;
  ExecutionOutcome outcome;
  ObjectOutcome acted{action.object_id, ObjectResult::Unmoved, 0, 0};
  bool judged = false;  // the acted-on object's result is final (removed, grasp failed)

  if (grasp) {
    const auto close = std::find_if(path.begin(), path.end(),
                                    [](const ToolWaypoint& w) { return w.phase == Phase::Close; });
    const Pose X_grasp = (close != path.end() ? *close : path[1]).X_WG;
    world_->set_fingers(opening, options_.physics.grasp_force);
    free_move_to(path.front().X_WG);
    move_to(X_grasp, options_.approach_speed);
    world_->set_fingers(0, options_.physics.grasp_force);  // close on the object, force-limited
    wait(options_.close_time);
    const double z_grasped = world_->object_pose(o).translation().z();
    move_to(path.back().X_WG, options_.lift_speed);
    wait(options_.min_settle_time);
    if (world_->object_pose(o).translation().z() - z_grasped < kLiftedRise) {
      acted.result = ObjectResult::GraspFailed;
      outcome.events.push_back(action.object_id + ": grasp failed (the object was not lifted)");
      world_->set_fingers(opening, options_.physics.grasp_force);
      wait(options_.open_time);
      move_to(raised(world_->hand(), kRetreat), options_.approach_speed);
      judged = true;
    } else {
      // Carry over the bin, the object's bottom release_height above the rim, and let go.
      scene::SceneObject held = scene_.objects[o];
      held.X_WO = world_->object_pose(o);
      const double hang = world_->hand().translation().z() - scene::solid_of(held).min_z();
      const Bin& bin = world_->bin();
      const Vec3 rim = bin.X_WB * Vec3(0, 0, bin.size.z());
      Pose release = world_->hand();
      release.translation() = rim + Vec3(0, 0, options_.release_height + hang);
      Pose over = world_->hand();
      over.translation().z() = std::max({safe_height() + hang, release.translation().z(),
                                         over.translation().z()});
      move_to(over, options_.lift_speed);
      Pose above_release = release;
      above_release.translation().z() = over.translation().z();
      move_to(above_release, options_.carry_speed);
      move_to(release, options_.carry_speed);
      world_->set_fingers(opening, options_.physics.grasp_force);
      wait(options_.open_time);
      move_to(raised(world_->hand(), kRetreat), options_.free_speed);
    }
  } else {
    world_->set_fingers(g.closed_opening, options_.physics.push_finger_force);
    free_move_to(path[0].X_WG);
    move_to(path[1].X_WG, options_.approach_speed);
    // Along the straight push line from its start, by the push length plus the gap (the points
    // between lie on the line; the clearing loop's reachability check goes that far too; a path
    // whose end falls short of it is extended along d).
    const Vec3 d = action.push_direction_W.normalized();
    Pose end = path[path.size() - 2].X_WG;
    const double travel = travel_of(action, scene_.planning);
    const Vec3 along = end.translation() - path[1].X_WG.translation();
    if (along.dot(d) < travel) end.translation() += (travel - along.dot(d)) * d;
    if (action.pull) {
      // Press on the top, then drag along the line pressing (the fingers' friction carries the
      // object), then let go upwards.
      const PhysicsParameters& physics = options_.physics;
      const double force = std::min(physics.pull_max_force, physics.pull_press_weights *
                                                                world_->object_mass(o) * kGravity);
      press_offset_ = 0;
      const int press_steps = static_cast<int>(std::ceil(kPressTime / physics.timestep));
      for (int k = 0; k < press_steps; ++k) press_step(path[1].X_WG, o, force);
      pressing_move_to(end, options_.push_speed, o, force);
      press_offset_ = 0;
    } else {
      move_to(end, options_.push_speed);
    }
    move_to(raised(end, path.back().X_WG.translation().z() - end.translation().z()),
            options_.approach_speed);
  }
  settle();

  // Judge from the simulated state.
  const Bin& bin = world_->bin();
  const double top = scene_.table.top_z();
  for (int i = 0; i < n; ++i) {
    if (!on_table_[i]) continue;
    const Pose after = world_->object_pose(i);
    const Vec3 p_B = bin.X_WB.inverse() * after.translation();
    const bool in_bin = std::abs(p_B.x()) <= bin.size.x() / 2 &&
                        std::abs(p_B.y()) <= bin.size.y() / 2 && p_B.z() <= bin.size.z();
    const double moved = (after.translation() - before[i].translation()).norm();
    const double turned = turn_between(before[i].linear(), after.linear());
    ObjectOutcome result{scene_.objects[i].id, ObjectResult::Moved, moved, turned};
    if (in_bin) {
      result.result = ObjectResult::Removed;
      if (i != o) outcome.events.push_back(scene_.objects[i].id + " fell into the bin");
    } else if (after.translation().z() < top - kBelowTable) {
      result.result = ObjectResult::FellOff;
      outcome.events.push_back(scene_.objects[i].id + " fell off the table");
      fell_off_.push_back(scene_.objects[i].id);
    } else if (i == o && judged) {
      result.result = acted.result;
    } else if (i == o && grasp) {
      result.result = ObjectResult::Dropped;  // it was lifted (else judged above), not in the bin
      outcome.events.push_back(action.object_id + " was dropped (it is not in the bin)");
    } else if (moved <= kMovedLength && turned <= kTurnedAngle) {
      if (i != o) continue;
      result.result = ObjectResult::Unmoved;
      outcome.events.push_back(action.object_id + " did not move");
    } else if (i == o) {
      const Vec3 planned = before[i].translation() +
                           action.push_direction_W.normalized() * action.push_length;
      outcome.events.push_back(action.object_id + " moved " + metres(moved) + " (planned " +
                               metres(action.push_length) + "), " +
                               metres((after.translation() - planned).norm()) +
                               " from the planned place, turned " + degrees(turned));
    } else {
      outcome.events.push_back(scene_.objects[i].id + " moved " + metres(moved) + ", turned " +
                               degrees(turned) + " (pushed along)");
    }
    if (result.result == ObjectResult::Removed || result.result == ObjectResult::FellOff) {
      on_table_[i] = false;
      world_->park(i);
    }
    if (result.result != ObjectResult::Unmoved && result.result != ObjectResult::GraspFailed) {
      outcome.changed = true;
    }
    outcome.objects.push_back(std::move(result));
  }
  outcome.simulated_s = world_->time() - t0;
  return outcome;
}

}  // namespace tabula::sim
