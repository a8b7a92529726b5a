#include "tabula/predicates/push.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <tuple>

#include "tabula/predicates/gripper.hpp"
#include "tabula/predicates/internal/world.hpp"
#include "tabula/predicates/object_model.hpp"

namespace tabula::predicates {

using geometry::Pose;
using geometry::Vec2;
using geometry::Vec3;

namespace {

// Lengths closer than this (metres) are the same scan candidate; components of d below this do
// not reach a table edge.
constexpr double kLengthEpsilon = 1e-9;

Vec2 horizontal_unit(const Vec3& v_W) { return Vec2(v_W.x(), v_W.y()).normalized(); }

std::string format(const char* pattern, double a, double b = 0) {
  char text[200];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

}  // namespace

double back_face_distance(const ObjectModel& object, const Vec3& direction_W) {
  const Vec2 d = horizontal_unit(direction_W);
  return support(object.footprint, -d) + footprint_centroid(object.footprint).dot(d);
}

Pose push_start_pose(const ObjectModel& object, const Vec3& direction_W, double table_top_z,
                     const scene::PlanningParameters& planning) {
  const Vec2 d = horizontal_unit(direction_W);
  const double behind =
      back_face_distance(object, direction_W) + planning.push_backoff + planning.push_gap;
  const Vec2 p = footprint_centroid(object.footprint) - behind * d;
  const double fingertip_z = std::max(table_top_z + planning.push_tip_clearance,
                                      object.top_z - planning.push_below_top);
  return pointing_down_pose(Vec3(p.x(), p.y(), fingertip_z), Vec3(d.x(), d.y(), 0));
}

double push_travel(double length, const scene::PlanningParameters& planning) {
  return length + planning.push_gap;
}

double table_edge_limit(const std::vector<Vec2>& footprint, const Vec3& direction_W,
                        const scene::Table& table) {
  const Pose X_TW = table.X_WT.inverse();
  const Vec3 d_T = X_TW.linear() * Vec3(direction_W.x(), direction_W.y(), 0);
  const Vec2 half_size = table.size / 2;
  double limit = std::numeric_limits<double>::infinity();
  for (const Vec2& p_W : footprint) {
    const Vec3 p_T = X_TW * Vec3(p_W.x(), p_W.y(), table.top_z());
    for (int axis = 0; axis < 2; ++axis) {
      for (const double side : {1.0, -1.0}) {
        const double towards_edge = side * d_T[axis];
        if (towards_edge <= kLengthEpsilon) continue;
        limit = std::min(limit, (half_size[axis] - side * p_T[axis]) / towards_edge);
      }
    }
  }
  return limit;
}

namespace internal {
namespace {

// One push being computed: the scan grid and, per candidate, the swept solids (built lazily and
// shared by every neighbour's query).
class PushScan {
 public:
  PushScan(const World& world, int o, const Vec3& d, const GripperBody& gripper_start,
           std::vector<double> lengths)
      : world_(world), o_(o), d_(d), gripper_start_(gripper_start), lengths_(std::move(lengths)),
        object_sweeps_(lengths_.size()), gripper_sweeps_(lengths_.size()) {}

  int size() const { return static_cast<int>(lengths_.size()); }
  double length(int j) const { return lengths_[j]; }

  const Body& object_sweep(int j) {
    if (!object_sweeps_[j]) {
      const Vec3 v = lengths_[j] * d_;
      object_sweeps_[j] = Body{world_.objects[o_].solid.swept(v), world_.bounds[o_].swept(v)};
    }
    return *object_sweeps_[j];
  }
  const GripperBody& gripper_sweep(int j) {
    if (!gripper_sweeps_[j]) {
      gripper_sweeps_[j] = gripper_start_.swept(push_travel(lengths_[j], world_.planning()) * d_);
    }
    return *gripper_sweeps_[j];
  }

  // Whether b is met by o's or the gripper's sweep up to candidate j (monotone in j).
  bool met(int b, int j) {
    const Body body = world_.body(b);
    const double tolerance = world_.planning().contact_tolerance;
    return meets(body, object_sweep(j), tolerance) || meets(body, gripper_sweep(j), tolerance);
  }

  // The first candidate index at which b is met, or size() if never.
  int first_met(int b) {
    const int last = size() - 1;
    const double tolerance = world_.planning().contact_tolerance;
    const Vec3 object_travel = lengths_[last] * d_;
    const Vec3 gripper_travel = push_travel(lengths_[last], world_.planning()) * d_;
    const bool may_meet =
        may_penetrate(world_.bounds[b], world_.bounds[o_].swept(object_travel), tolerance) ||
        may_penetrate(world_.bounds[b], gripper_start_.bounds.swept(gripper_travel), tolerance);
    if (!may_meet || !met(b, last)) return size();
    int low = 0, high = last;  // met at high; find the least such index
    while (low < high) {
      const int middle = (low + high) / 2;
      if (met(b, middle)) high = middle; else low = middle + 1;
    }
    return low;
  }

 private:
  const World& world_;
  int o_;
  Vec3 d_;
  const GripperBody& gripper_start_;
  std::vector<double> lengths_;
  std::vector<std::optional<Body>> object_sweeps_;
  std::vector<std::optional<GripperBody>> gripper_sweeps_;
};

bool may_block(const Aabb& a, const Aabb& gripper, double clearance, double tolerance) {
  return lower_bound_distance(a, gripper) < clearance || may_penetrate(a, gripper, tolerance);
}

// Whether o, translated by v, is graspable there and clear of every other grasp, ignoring the
// objects marked in `ignored`.
bool clear_after(const World& world, int o, const Vec3& v, const std::vector<char>& ignored) {
  const scene::PlanningParameters& planning = world.planning();
  const double clearance = planning.grasp_clearance;
  const double tolerance = planning.contact_tolerance;
  const int n = static_cast<int>(world.objects.size());

  if (world.grasps[o].graspable) {
    const Aabb gripper_bounds = world.grasp_grippers[o].bounds.translated(v);
    std::optional<GripperBody> gripper;
    for (int b = 0; b < n; ++b) {
      if (ignored[b] || !may_block(world.bounds[b], gripper_bounds, clearance, tolerance)) continue;
      if (!gripper) gripper = world.grasp_grippers[o].translated(v);
      if (blocks_gripper(world.body(b), *gripper, clearance, tolerance)) return false;
    }
  }
  const Aabb moved_bounds = world.bounds[o].translated(v);
  std::optional<Body> moved;
  for (int b = 0; b < n; ++b) {
    if (ignored[b] || !world.grasps[b].graspable) continue;
    if (!may_block(moved_bounds, world.grasp_grippers[b].bounds, clearance, tolerance)) continue;
    if (!moved) moved = Body{world.objects[o].solid.translated(v), moved_bounds};
    if (blocks_gripper(*moved, world.grasp_grippers[b], clearance, tolerance)) return false;
  }
  return true;
}

// The least clearance between the moving gripper and the objects not ignored (+∞ if none).
double least_clearance(const World& world, const GripperBody& gripper_sweep,
                       const std::vector<char>& ignored) {
  struct Candidate {
    double lower_bound;
    int object;
    int part;
  };
  std::vector<Candidate> candidates;
  for (int b = 0; b < static_cast<int>(world.objects.size()); ++b) {
    if (ignored[b]) continue;
    for (int part = 0; part < kGripperParts; ++part) {
      candidates.push_back(
          {lower_bound_distance(world.bounds[b], gripper_sweep.parts[part].bounds), b, part});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.lower_bound, x.object, x.part) < std::tie(y.lower_bound, y.object, y.part);
  });
  double best = std::numeric_limits<double>::infinity();
  for (const Candidate& c : candidates) {
    if (c.lower_bound >= best) break;
    best = std::min(best, geometry::distance(world.objects[c.object].solid,
                                             gripper_sweep.parts[c.part].solid));
  }
  return std::max(best, 0.0);
}

std::vector<double> scan_lengths(double first, double last) {
  std::vector<double> lengths;
  const int steps = static_cast<int>(std::floor((last - first) / kPushScanStep + kLengthEpsilon));
  for (int j = 0; j <= steps; ++j) lengths.push_back(first + j * kPushScanStep);
  if (last - lengths.back() > kLengthEpsilon) lengths.push_back(last);
  return lengths;
}

}  // namespace

PushOption compute_push(const World& world, int o, int k) {
  const scene::Scene& scene = *world.scene;
  const scene::PlanningParameters& planning = scene.planning;
  const ObjectModel& object = world.objects[o];
  const Vec3 d = object.push_directions_W[k];
  const int n = static_cast<int>(world.objects.size());

  PushOption push;
  push.direction_W = d;
  push.X_WG_start = push_start_pose(object, d, scene.table.top_z(), planning);
  const GripperBody gripper_start = GripperBody::of(
      gripper_solids(scene.gripper, push.X_WG_start, scene.gripper.closed_opening));

  // o itself and its stack partners are never blockers, obstacles or grasps to keep clear of.
  std::vector<char> excluded(n, 0);
  excluded[o] = 1;
  for (const int partner : world.stack_partners(o)) excluded[partner] = 1;

  const double edge = table_edge_limit(object.footprint, d, scene.table);
  const bool graspable = world.grasps[o].graspable;
  const char* goal = graspable ? "graspable" : "clear of the other grasps";

  std::vector<double> lengths;
  if (planning.fixed_length_push) {
    const double extent = std::max(planning.min_push, extent_along(object.footprint, horizontal_unit(d)));
    if (extent > planning.max_push + kLengthEpsilon) {
      push.reason = format("longer than the maximum push (%.3f m > %.3f m)", extent,
                           planning.max_push);
      return push;
    }
    if (extent > edge + kLengthEpsilon) {
      push.reason = format("would leave the table (a %.3f m push, the table edge is %.3f m away)",
                           extent, std::max(edge, 0.0));
      return push;
    }
    lengths = {extent};
  } else {
    const double end = std::min(planning.max_push, edge);
    if (end < planning.min_push - kLengthEpsilon) {
      push.reason = std::string("would leave the table before it is ") + goal +
                    format(" (the table edge is %.3f m away)", std::max(edge, 0.0));
      return push;
    }
    lengths = scan_lengths(planning.min_push, std::max(end, planning.min_push));
  }

  PushScan scan(world, o, d, gripper_start, std::move(lengths));
  std::vector<int> first_met(n, scan.size());
  for (int b = 0; b < n; ++b) {
    if (!excluded[b]) first_met[b] = scan.first_met(b);
  }

  int found = -1;
  std::vector<char> ignored = excluded;  // excluded ∪ blockers(s_j)
  for (int j = 0; j < scan.size() && found < 0; ++j) {
    for (int b = 0; b < n; ++b) {
      if (first_met[b] <= j) ignored[b] = 1;
    }
    if (planning.fixed_length_push || clear_after(world, o, scan.length(j) * d, ignored)) found = j;
  }
  if (found < 0) {
    push.reason = edge < planning.max_push
                      ? std::string("would leave the table before it is ") + goal +
                            format(" (the table edge is %.3f m away)", edge)
                      : std::string("not ") + goal + format(" within %.2f m", planning.max_push);
    return push;
  }

  push.offered = true;
  push.length = scan.length(found);
  for (int b = 0; b < n; ++b) {
    if (first_met[b] <= found) push.blockers.push_back(b);
  }
  push.d_min = least_clearance(world, scan.gripper_sweep(found), ignored);
  push.cost = push_cost(push.d_min, planning);
  return push;
}

}  // namespace internal
}  // namespace tabula::predicates
