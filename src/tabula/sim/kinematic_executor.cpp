#include "tabula/sim/kinematic_executor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "tabula/geometry/convex_solid.hpp"
#include "tabula/sim/action_target.hpp"

namespace tabula::sim {

namespace {

using geometry::ConvexSolid;
using geometry::Vec3;

/// Bisection steps for where a blocked push stops: 2⁻²⁰ of the push, well under a micrometre.
constexpr int kStopBisections = 20;
/// Moves shorter than this change nothing.
constexpr double kNoMotion = 1e-9;

std::string format_length(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m", metres);
  return text;
}

int index_of(const scene::Scene& world, const std::string& id) {
  const int i = scene::find_object(world, id);
  if (i < 0) throw std::invalid_argument("no object '" + id + "' in the world");
  return i;
}

/// The first object (other than o) that `solid` meets, or -1.
int first_met(const scene::Scene& world, int o, const ConvexSolid& solid) {
  for (int b = 0; b < static_cast<int>(world.objects.size()); ++b) {
    if (b == o) continue;
    if (geometry::penetrates(solid, scene::solid_of(world.objects[b]),
                             world.planning.contact_tolerance)) {
      return b;
    }
  }
  return -1;
}

bool centre_on_table(const scene::Table& table, const Vec3& p_W) {
  const Vec3 p_T = table.X_WT.inverse() * p_W;
  return std::abs(p_T.x()) <= table.size.x() / 2 && std::abs(p_T.y()) <= table.size.y() / 2;
}

}  // namespace

KinematicExecutor::KinematicExecutor(scene::Scene world, KinematicOptions options)
    : world_(std::move(world)), options_(options), random_(options.seed) {
  if (!(options_.push_noise >= 0)) throw std::invalid_argument("push noise must be ≥ 0");
}

ExecutionOutcome KinematicExecutor::execute(const ActionCommand& action) {
  if (action.by_geometry) return execute_by_geometry(action);
  const int o = index_of(world_, action.object_id);
  ExecutionOutcome outcome;
  if (action.kind == ActionKind::Grasp) {
    world_.objects.erase(world_.objects.begin() + o);
    outcome.changed = true;
    return outcome;
  }
  return push(o, action.push_direction_W, action.push_length);
}

ExecutionOutcome KinematicExecutor::execute_by_geometry(const ActionCommand& action) {
  ExecutionOutcome outcome;
  if (action.kind == ActionKind::Grasp) {
    const int o = grasp_target(world_, action.X_WG_grasp);
    if (o < 0) {
      outcome.events.push_back("the grasp of " + action.object_id + " closed on nothing");
      return outcome;
    }
    const std::string id = world_.objects[static_cast<std::size_t>(o)].id;
    if (id != action.object_id) {
      outcome.events.push_back(action.object_id + ": the gripper took the world's " + id);
    }
    world_.objects.erase(world_.objects.begin() + o);
    outcome.changed = true;
    outcome.objects.push_back({id, ObjectResult::Removed, 0, 0});
    return outcome;
  }
  if (action.pull) {  // the object under the gripper pressed on its top
    const int o = grasp_target(world_, action.X_WG_push_start);
    if (o < 0) {
      outcome.events.push_back("the pull of " + action.object_id + " met nothing");
      return outcome;
    }
    return push(o, action.push_direction_W, action.push_length);
  }
  const PushContact contact = push_contact(world_, action);
  if (contact.object < 0) {
    outcome.events.push_back("the push of " + action.object_id + " met nothing");
    return outcome;
  }
  const std::string id = world_.objects[static_cast<std::size_t>(contact.object)].id;
  if (id != action.object_id) {
    outcome.events.push_back(action.object_id + ": the push met the world's " + id);
  }
  ExecutionOutcome pushed = push(contact.object, action.push_direction_W,
                                 std::max(0.0, action.push_travel - contact.before_m));
  outcome.changed = pushed.changed;
  outcome.events.insert(outcome.events.end(), pushed.events.begin(), pushed.events.end());
  return outcome;
}

ExecutionOutcome KinematicExecutor::push(int o, const Vec3& direction_W, double length) {
  ExecutionOutcome outcome;
  const std::string label = world_.objects[static_cast<std::size_t>(o)].id;
  double distance_factor = 1;
  double turn = 0;
  if (options_.push_noise > 0) {
    std::normal_distribution<double> noise(0.0, options_.push_noise);
    distance_factor = std::max(0.0, 1 + noise(random_));
    turn = noise(random_);
  }
  const Vec3 planned = direction_W.normalized() * length * distance_factor;
  scene::SceneObject& object = world_.objects[o];
  const ConvexSolid start = scene::solid_of(object);

  // The object slides until it would run into another: the largest fraction t whose sweep is clear.
  double t = 1;
  const int hit = first_met(world_, o, start.swept(planned));
  if (hit >= 0) {
    double clear = 0;
    double blocked = 1;
    for (int i = 0; i < kStopBisections; ++i) {
      const double mid = (clear + blocked) / 2;
      (first_met(world_, o, start.swept(planned * mid)) < 0 ? clear : blocked) = mid;
    }
    t = clear;
    outcome.events.push_back(label + " stopped " +
                             format_length((1 - t) * planned.norm()) + " short against " +
                             world_.objects[hit].id);
  } else if (distance_factor != 1) {
    outcome.events.push_back(label + " moved " + format_length(planned.norm()) +
                             " (planned " + format_length(length) + ")");
  }
  const Vec3 moved = planned * t;
  const geometry::Pose before = object.X_WO;
  object.X_WO.pretranslate(moved);
  if (turn != 0) {
    geometry::Pose turned = object.X_WO;
    turned.linear() = Eigen::AngleAxisd(turn, Vec3::UnitZ()).toRotationMatrix() * turned.linear();
    scene::SceneObject candidate = object;
    candidate.X_WO = turned;
    if (first_met(world_, o, scene::solid_of(candidate)) < 0) {
      object.X_WO = turned;
    } else {
      outcome.events.push_back(label + " could not turn (it would meet a neighbour)");
    }
  }
  outcome.changed = moved.norm() > kNoMotion || object.X_WO.linear() != before.linear();
  if (!centre_on_table(world_.table, object.X_WO.translation())) {
    outcome.events.push_back(label + " fell off the table");
    world_.objects.erase(world_.objects.begin() + o);
    outcome.changed = true;
  }
  return outcome;
}

}  // namespace tabula::sim
