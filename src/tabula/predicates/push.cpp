#include "tabula/predicates/push.hpp"

#include "tabula/common/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#include "tabula/predicates/grasp.hpp"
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
// Margin (metres) by which push_reuse wants a changed object clear of a sweep: far more than the
// rounding of the queries, so that what is clear of the whole sweep is surely clear of any part.
constexpr double kReuseSlack = 1e-6;

Vec2 horizontal_unit(const Vec3& v_W) { return Vec2(v_W.x(), v_W.y()).normalized(); }

// Ids in messages are cut to this many characters (then "…"), as everywhere in tabula.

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
  const double fingertip_z =
      std::max(table_top_z + planning.push_tip_clearance, object.top_z - planning.push_below_top);
  return pointing_down_pose(Vec3(p.x(), p.y(), fingertip_z), Vec3(d.x(), d.y(), 0));
}

Pose pull_start_pose(const ObjectModel& object, const Vec3& direction_W) {
  const Vec2 c = footprint_centroid(object.footprint);
  const Vec2 d = horizontal_unit(direction_W);
  return pointing_down_pose(Vec3(c.x(), c.y(), object.top_z), Vec3(d.x(), d.y(), 0));
}

Pose graspable_pull_start_pose(const ObjectModel& object, const Vec3& direction_W,
                               const scene::GripperParameters& gripper) {
  const Vec2 d = horizontal_unit(direction_W);
  // Closing axis along o's principal axis (d1): the closed gripper's longer side along o's.
  const Vec2 a = horizontal_unit(object.push_directions_W[0]);
  const Vec2 across(-a.y(), a.x());
  const double half_x = gripper.closed_opening / 2 + gripper.finger_width;
  const double half_y = gripper.finger_depth / 2;
  const double gripper_back = half_x * std::abs(a.dot(d)) + half_y * std::abs(across.dot(d));
  const double back = back_face_distance(object, direction_W);
  const double front = back_face_distance(object, -direction_W);
  const double ahead = std::max(0.0, std::min(gripper_back - back, front / 2));
  const Vec2 c = footprint_centroid(object.footprint) + ahead * d;
  return pointing_down_pose(Vec3(c.x(), c.y(), object.top_z), Vec3(a.x(), a.y(), 0));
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

// A small set of object indices (a push's excluded and ignored objects), sorted: a push never
// allocates anything as large as the scene.
struct IndexSet {
  std::vector<int> items;  ///< ascending, no repeats
  bool contains(int i) const { return std::binary_search(items.begin(), items.end(), i); }
  void insert(int i) {
    const auto at = std::lower_bound(items.begin(), items.end(), i);
    if (at == items.end() || *at != i) items.insert(at, i);
  }
};

// One push being computed: the scan grid, the swept solids at each candidate (built lazily,
// shared by every neighbour's query), and what is known so far about when each neighbour b is
// first met. met(b, j) is monotone in j (the sweep over [0, s] grows with s), so every answer
// bounds the others; so do the swept bounds, which give for free the first candidate at which
// the exact query can succeed at all.
class PushScan {
 public:
  PushScan(const World& world, int o, int k, const GripperParts& gripper_start,
           std::vector<double> lengths)
      : world_(world),
        o_(o),
        k_(k),
        d_(world.objects[o].push_directions_W[k]),
        gripper_start_(gripper_start),
        lengths_(std::move(lengths)),
        met_from_(size()) {
    for (int p = 0; p < kGripperParts; ++p) {
      part_bounds_[p] = Aabb::of_box(gripper_start_[p].size, gripper_start_[p].X_WP);
    }
  }

  int size() const { return static_cast<int>(lengths_.size()); }
  double length(int j) const { return lengths_[j]; }
  double travel(int j) const { return push_travel(lengths_[j], world_.planning()); }

  /// Whether b is met by o's or the gripper's sweep over candidate j.
  bool met(int b, int j) {
    Known& known = known_of(b);
    if (j >= known.met_from) return true;
    if (j <= known.not_met_up_to) return false;
    const Reach& reach = reach_of(b);
    const double tolerance = world_.planning().contact_tolerance;
    bool result = j >= reach.object_from && meets(world_.body(b), object_sweep(j), tolerance);
    for (int p = 0; p < kGripperParts && !result; ++p) {
      result = j >= reach.part_from[p] && meets(world_.body(b), part_sweep(j, p), tolerance);
    }
    if (result)
      known.met_from = j;
    else
      known.not_met_up_to = j;
    return result;
  }

  /// o's sweep over candidate j (built once).
  const Body& object_sweep(int j) {
    std::optional<Body>& sweep = object_sweeps_[j];
    if (!sweep) {
      const Vec3 v = lengths_[j] * d_;
      sweep = Body{world_.objects[o_].solid.swept(v), world_.bounds[o_].swept(v)};
    }
    return *sweep;
  }
  /// The bounds of object_sweep(j), without building it.
  Aabb object_sweep_bounds(int j) const { return world_.bounds[o_].swept(lengths_[j] * d_); }

  /// The sweep of gripper part p over candidate j (built once).
  const Body& part_sweep(int j, int p) {
    std::optional<Body>& sweep = part_sweeps_[j][p];
    if (!sweep) {
      if (!start_solids_) {
        const GripperShapes& shapes = world_.gripper_shapes[o_];
        const int axis = k_ / kDirectionsPerAxis;
        start_solids_ = GripperSolids{shapes.finger[axis].at(gripper_start_[0]),
                                      shapes.finger[axis].at(gripper_start_[1]),
                                      shapes.closed_palm[axis].at(gripper_start_[2])};
      }
      const Vec3 v = travel(j) * d_;
      sweep = Body{(*start_solids_)[p].swept(v), part_bounds_[p].swept(v)};
    }
    return *sweep;
  }
  /// The bounds of part_sweep(j, p), without building it.
  Aabb part_sweep_bounds(int j, int p) const { return part_bounds_[p].swept(travel(j) * d_); }

  /// The first candidate in (j, k] at which b is met, given it is not met at j and is at k.
  int first_met(int b, int j, int k) {
    const Known& known = known_of(b);
    int low = std::max({j + 1, known.not_met_up_to + 1, reach_of(b).first()});
    int high = std::min(k, known.met_from);
    while (low < high) {
      const int middle = (low + high) / 2;
      if (met(b, middle))
        high = middle;
      else
        low = middle + 1;
    }
    return low;
  }

 private:
  // The first candidates at which b's bounds and those of each sweep overlap deeper than the
  // tolerance (size() if never): before them the exact queries cannot succeed.
  struct Reach {
    int object_from = 0;
    std::array<int, kGripperParts> part_from{};
    int first() const {
      return std::min(object_from, *std::min_element(part_from.begin(), part_from.end()));
    }
  };

  // What is known about b so far (nothing, when first asked).
  struct Known {
    int met_from;            ///< met at and after this candidate (size(): not known)
    int not_met_up_to = -1;  ///< not met up to this candidate (−1: not known)
    std::optional<Reach> reach;
  };
  Known& known_of(int b) { return known_.try_emplace(b, Known{met_from_, -1, std::nullopt}).first->second; }

  const Reach& reach_of(int b) {
    std::optional<Reach>& known_reach = known_of(b).reach;
    if (!known_reach) {
      const double tolerance = world_.planning().contact_tolerance;
      const Aabb& bounds = world_.bounds[b];
      Reach reach;
      reach.object_from = first_candidate([&](int k) {
        return may_penetrate(bounds, world_.bounds[o_].swept(lengths_[k] * d_), tolerance);
      });
      for (int p = 0; p < kGripperParts; ++p) {
        reach.part_from[p] = first_candidate([&](int k) {
          return may_penetrate(bounds, part_bounds_[p].swept(travel(k) * d_), tolerance);
        });
      }
      known_reach = reach;
    }
    return *known_reach;
  }

  // The least candidate satisfying a predicate monotone in the candidate (size() if none).
  template <class Predicate>
  int first_candidate(Predicate holds) const {
    int low = 0, high = size();
    while (low < high) {
      const int middle = (low + high) / 2;
      if (holds(middle))
        high = middle;
      else
        low = middle + 1;
    }
    return low;
  }

  const World& world_;
  int o_;
  int k_;
  Vec3 d_;
  const GripperParts& gripper_start_;
  std::array<Aabb, kGripperParts> part_bounds_;
  std::optional<GripperSolids> start_solids_;  ///< the gripper at the push start
  std::vector<double> lengths_;
  // Built on demand, by candidate, and known facts by neighbour: a push consults few of either,
  // so nothing here grows with the number of candidates or of objects (node-based maps: the
  // references handed out stay valid).
  std::unordered_map<int, std::optional<Body>> object_sweeps_;
  std::unordered_map<int, std::array<std::optional<Body>, kGripperParts>> part_sweeps_;
  int met_from_;  ///< size(): the initial Known::met_from
  std::unordered_map<int, Known> known_;
};

bool may_block(const Aabb& a, const Aabb& gripper, double clearance, double tolerance) {
  return lower_bound_distance(a, gripper) < clearance || may_penetrate(a, gripper, tolerance);
}

// One way in which a neighbour b spoils a candidate: b too close to part `part` of o's grasp
// (of_o_grasp), or o too close to part `part` of b's grasp. Each is a distance between a fixed
// convex solid and one translated along d, a convex function of s, so the lengths at which it
// holds form one interval.
struct Obstruction {
  int b = -1;
  bool of_o_grasp = true;
  int part = 0;
  /// With of_o_grasp false: the open gripper of b's grasp (null: b's first, the paper's).
  const GripperBody* grasp = nullptr;
};

bool obstructs(const World& world, int o, const Obstruction& obstruction, const Vec3& v) {
  const scene::PlanningParameters& planning = world.planning();
  const double clearance = planning.grasp_clearance;
  const double tolerance = planning.contact_tolerance;
  if (obstruction.of_o_grasp) {
    const Body& part = world.grasp_grippers[o].parts[obstruction.part];
    return blocks_part(world.body(obstruction.b),
                       Body{part.solid.translated(v), part.bounds.translated(v)}, clearance,
                       tolerance);
  }
  const GripperBody& grasp =
      obstruction.grasp ? *obstruction.grasp : world.grasp_grippers[obstruction.b];
  return blocks_part(Body{world.objects[o].solid.translated(v), world.bounds[o].translated(v)},
                     grasp.parts[obstruction.part], clearance, tolerance);
}

// Something that keeps o, translated by v (candidate j), from being graspable there or clear of
// every other grasp, among the neighbours (push_neighbours) less blockers(s_j); nothing if o is
// clear. A
// neighbour in the way is asked whether it is a blocker only then, so most neighbours never
// need a swept solid.
std::optional<Obstruction> find_obstruction(const World& world, int o, int j, const Vec3& v,
                                            const std::vector<int>& neighbours, PushScan& scan) {
  const scene::PlanningParameters& planning = world.planning();
  const double clearance = planning.grasp_clearance;
  const double tolerance = planning.contact_tolerance;
  auto in_the_way = [&](int b) { return !scan.met(b, j); };

  if (world.grasps[o].graspable) {
    const GripperBody& grasp = world.grasp_grippers[o];
    std::array<std::optional<Body>, kGripperParts> moved_parts;
    for (const int b : neighbours) {
      if (!may_block(world.bounds[b], grasp.bounds.translated(v), clearance, tolerance)) continue;
      for (int p = 0; p < kGripperParts; ++p) {
        const Aabb part_bounds = grasp.parts[p].bounds.translated(v);
        if (!may_block(world.bounds[b], part_bounds, clearance, tolerance)) continue;
        if (!moved_parts[p]) moved_parts[p] = Body{grasp.parts[p].solid.translated(v), part_bounds};
        if (blocks_part(world.body(b), *moved_parts[p], clearance, tolerance)) {
          if (!in_the_way(b)) break;
          return Obstruction{b, true, p};
        }
      }
    }
  }
  const Aabb moved_bounds = world.bounds[o].translated(v);
  std::optional<Body> moved;
  for (const int b : neighbours) {
    if (!world.grasps[b].graspable) continue;
    const GripperBody& grasp = world.grasp_grippers[b];
    if (!may_block(moved_bounds, grasp.bounds, clearance, tolerance)) continue;
    for (int p = 0; p < kGripperParts; ++p) {
      if (!may_block(moved_bounds, grasp.parts[p].bounds, clearance, tolerance)) continue;
      if (!moved) moved = Body{world.objects[o].solid.translated(v), moved_bounds};
      if (blocks_part(*moved, grasp.parts[p], clearance, tolerance)) {
        if (!in_the_way(b)) break;
        return Obstruction{b, false, p};
      }
    }
  }
  return std::nullopt;
}

// The least candidate after j that the obstruction (present at j) leaves free: it holds on an
// interval of lengths, so from j on it is monotone — gallop, then bisect. size() if none.
template <class Holds>
int interval_end(Holds holds, int j, int limit) {
  int low = j + 1;  // holds before low
  int step = 1;
  while (low + step - 1 < limit && holds(low + step - 1)) {
    low += step;
    step *= 2;
  }
  int high = std::min(low + step - 1, limit);  // free at high, or high == limit
  while (low < high) {
    const int middle = (low + high) / 2;
    if (holds(middle))
      low = middle + 1;
    else
      high = middle;
  }
  return low;
}

int obstruction_end(const World& world, int o, const Obstruction& obstruction, int j,
                    const PushScan& scan, const Vec3& d, int limit) {
  return interval_end(
      [&](int k) { return obstructs(world, o, obstruction, scan.length(k) * d); }, j, limit);
}

// The least clearance between the gripper moving over candidate j and the objects not ignored
// whose bounds come closer than the safe distance n (+∞ if none, or if the least is ≥ n: only a
// clearance below n changes a cost, and so a far object never changes d_min). Exact distances
// in order of their lower bounds, until no bound can beat the best.
double least_clearance(const World& world, PushScan& scan, int j,
                       const std::vector<int>& neighbours, const IndexSet& ignored) {
  const double safe_distance = world.planning().safe_distance;
  // The sweeps' bounds first: a part's swept solid is built only for a candidate that needs an
  // exact distance (the same solid, so the same distance, as building them all up front).
  std::array<Aabb, kGripperParts> sweep_bounds;
  for (int part = 0; part < kGripperParts; ++part) sweep_bounds[part] = scan.part_sweep_bounds(j, part);
  struct Candidate {
    double lower_bound;
    int object;
    int part;
  };
  std::vector<Candidate> candidates;
  for (const int b : neighbours) {
    if (ignored.contains(b)) continue;
    for (int part = 0; part < kGripperParts; ++part) {
      const double lower_bound =
          lower_bound_distance(world.bounds[b], sweep_bounds[part]);
      if (lower_bound < safe_distance) candidates.push_back({lower_bound, b, part});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.lower_bound, x.object, x.part) < std::tie(y.lower_bound, y.object, y.part);
  });
  double best = std::numeric_limits<double>::infinity();
  for (const Candidate& c : candidates) {
    if (c.lower_bound >= best) break;
    best = std::min(
        best, geometry::distance(world.objects[c.object].solid, scan.part_sweep(j, c.part).solid));
  }
  return best < safe_distance ? std::max(best, 0.0) : std::numeric_limits<double>::infinity();
}

// The candidates {first, first + kPushScanStep, …, last}: never empty (first alone when
// last ≤ first). The count is computed in double and checked against kMaxPushScanCandidates
// before anything is allocated; beyond it, std::invalid_argument naming the object and limit.
std::vector<double> scan_lengths(double first, double last, const ObjectModel& object, int k) {
  const double steps = std::floor((last - first) / kPushScanStep + kLengthEpsilon);
  // +1 for the end itself, when it is off the grid.
  if (!(steps + 2 <= static_cast<double>(kMaxPushScanCandidates))) {
    char text[300];
    std::snprintf(text, sizeof text,
                  "planning.max_push: object \"%s\" dir%d: a push scan from %g m to %g m in "
                  "%g m steps has %g candidates, more than the %g supported (lower max_push or "
                  "the table size)",
                  common::cut_token(object.id).c_str(), k + 1, first, last, kPushScanStep, steps + 1,
                  static_cast<double>(kMaxPushScanCandidates));
    throw std::invalid_argument(text);
  }
  const int count = steps > 0 ? static_cast<int>(steps) + 1 : 1;
  std::vector<double> lengths;
  lengths.reserve(static_cast<std::size_t>(count) + 1);
  for (int j = 0; j < count; ++j) lengths.push_back(first + j * kPushScanStep);
  if (last - lengths.back() > kLengthEpsilon) lengths.push_back(last);
  return lengths;
}

// What a push is before any neighbour is consulted: its direction, start pose and gripper, the
// objects it never considers, and its candidate lengths — none when o alone rules the push out
// (then push.reason says why).
struct PushSetup {
  PushOption push;
  GripperParts gripper_start;
  IndexSet excluded;  ///< o and its stack partners
  double edge = 0;    ///< table_edge_limit
  std::vector<double> lengths;
};

// How the gripper moves o: from behind (a push), or on its top dragging it (a pull: of a push
// aside, push.hpp pull_start_pose; or until graspable, graspable_pull_start_pose).
enum class Mover { Push, Pull, GraspablePull };

PushSetup push_setup(const World& world, int o, int k, Mover mover = Mover::Push) {
  const scene::Scene& scene = *world.scene;
  const scene::PlanningParameters& planning = scene.planning;
  const ObjectModel& object = world.objects[o];
  const Vec3 d = object.push_directions_W[k];

  PushSetup setup;
  PushOption& push = setup.push;
  push.direction_W = d;
  push.X_WG_start =
      mover == Mover::Pull            ? pull_start_pose(object, d)
      : mover == Mover::GraspablePull ? graspable_pull_start_pose(object, d, scene.gripper)
                                      : push_start_pose(object, d, scene.table.top_z(), planning);
  setup.gripper_start = gripper_parts(scene.gripper, push.X_WG_start, scene.gripper.closed_opening);

  // o itself and its stack partners are never blockers, obstacles or grasps to keep clear of.
  setup.excluded.items = world.stack_partners(o);
  setup.excluded.insert(o);

  setup.edge = table_edge_limit(object.footprint, d, scene.table);
  const double edge = setup.edge;
  const char* goal = world.grasps[o].graspable ? "graspable" : "clear of the other grasps";
  if (planning.fixed_length_push) {
    const double extent =
        std::max(planning.min_push, extent_along(object.footprint, horizontal_unit(d)));
    if (extent > planning.max_push + kLengthEpsilon) {
      push.reason =
          format("longer than the maximum push (%.3f m > %.3f m)", extent, planning.max_push);
    } else if (extent > edge + kLengthEpsilon) {
      push.reason = format("would leave the table (a %.3f m push, the table edge is %.3f m away)",
                           extent, std::max(edge, 0.0));
    } else {
      setup.lengths = {extent};
    }
    return setup;
  }
  const double end = std::min(planning.max_push, edge);
  if (end < planning.min_push - kLengthEpsilon) {
    push.reason = std::string("would leave the table before it is ") + goal +
                  format(" (the table edge is %.3f m away)", std::max(edge, 0.0));
    return setup;
  }
  setup.lengths = scan_lengths(planning.min_push, std::max(end, planning.min_push), object, k);
  return setup;
}

// The objects, ascending, that a push with candidates (setup.lengths not empty) can consult at
// all: not excluded, and whose bounds or open gripper's bounds (World::reach_bounds) come within
// the farthest distance any of its tests looks (grasp_clearance, safe_distance; the contact
// tolerance when negative) of what the push moves over its whole scan — o, o's open gripper at
// the grasp pose and the closed gripper's parts, each swept from the first candidate to the
// last. Every other object is one whose bounds alone already answer each test "no".
// What push_neighbours looks around: the region the push moves over its whole scan, and how far
// from it its tests look.
struct PushReach {
  Aabb region;
  double margin = 0;
};

PushReach push_reach(const World& world, int o, const PushSetup& setup) {
  const scene::PlanningParameters& planning = world.planning();
  const Vec3 d = setup.push.direction_W;
  const double first = setup.lengths.front(), last = setup.lengths.back();
  auto swept_both_ways = [&](const Aabb& box, double from, double to) {
    return box.swept(from * d).merged(box.swept(to * d));
  };
  Aabb region = swept_both_ways(world.bounds[o], first, last);
  if (world.grasps[o].graspable) {
    region = region.merged(swept_both_ways(world.grasp_grippers[o].bounds, first, last));
  }
  for (const GripperPart& part : setup.gripper_start) {
    region = region.merged(swept_both_ways(Aabb::of_box(part.size, part.X_WP),
                                           push_travel(first, planning),
                                           push_travel(last, planning)));
  }
  const double margin = std::max({planning.grasp_clearance, planning.safe_distance, 0.0}) +
                        std::max(-planning.contact_tolerance, 0.0);
  return {region, margin};
}

std::vector<int> push_neighbours(const World& world, int o, const PushSetup& setup) {
  const PushReach reach = push_reach(world, o, setup);
  std::vector<int> neighbours = world.near(reach.region, reach.margin);
  neighbours.erase(std::remove_if(neighbours.begin(), neighbours.end(),
                                  [&](int b) { return setup.excluded.contains(b); }),
                   neighbours.end());
  return neighbours;
}

// The push (or, with `pull`, the pull) of o along k by the paper's rule: compute_push's scan.
PushOption scan_push(const World& world, int o, int k, bool pull) {
  const scene::PlanningParameters& planning = world.planning();
  PushSetup setup = push_setup(world, o, k, pull ? Mover::GraspablePull : Mover::Push);
  setup.push.pull = pull;
  PushOption& push = setup.push;
  if (setup.lengths.empty()) return push;
  const Vec3 d = push.direction_W;
  const std::vector<int> neighbours = push_neighbours(world, o, setup);

  PushScan scan(world, o, k, setup.gripper_start, std::move(setup.lengths));
  int found = -1;
  if (planning.fixed_length_push) {
    found = 0;
  } else {
    // Candidates skipped are spoilt by the obstruction found: until it ends or its object
    // becomes a blocker (then ignored), whichever comes first.
    for (int j = 0; j < scan.size();) {
      const std::optional<Obstruction> obstruction =
          find_obstruction(world, o, j, scan.length(j) * d, neighbours, scan);
      if (!obstruction) {
        found = j;
        break;
      }
      const int end = obstruction_end(world, o, *obstruction, j, scan, d, scan.size());
      // Its object may become a blocker before the obstruction ends: then from there on.
      j = end - 1 > j && scan.met(obstruction->b, end - 1)
              ? scan.first_met(obstruction->b, j, end - 1)
              : end;
    }
  }
  if (found < 0) {
    const char* goal = world.grasps[o].graspable ? "graspable" : "clear of the other grasps";
    push.reason = setup.edge < planning.max_push
                      ? std::string("would leave the table before it is ") + goal +
                            format(" (the table edge is %.3f m away)", setup.edge)
                      : std::string("not ") + goal + format(" within %.2f m", planning.max_push);
    return push;
  }

  push.offered = true;
  push.length = scan.length(found);
  IndexSet ignored = setup.excluded;  // excluded ∪ blockers(L)
  for (const int b : neighbours) {
    if (scan.met(b, found)) {
      push.blockers.push_back(b);
      ignored.insert(b);
    }
  }
  push.d_min = least_clearance(world, scan, found, neighbours, ignored);
  push.cost = push_cost(push.d_min, planning);
  return push;
}

}  // namespace

TowardsBase towards_base_components(const ObjectModel& object, const Vec3& p_WB) {
  const Vec2 c = footprint_centroid(object.footprint);
  const Vec2 to_base(p_WB.x() - c.x(), p_WB.y() - c.y());
  TowardsBase out;
  out.distance = to_base.norm();
  out.along.reserve(object.push_directions_W.size());
  for (const Vec3& d : object.push_directions_W) {
    out.along.push_back(d.x() * to_base.x() + d.y() * to_base.y());
  }
  return out;
}

int towards_base(const ObjectModel& object, const Vec3& p_WB) {
  const std::vector<double> along = towards_base_components(object, p_WB).along;
  int best = -1;
  double best_dot = 0;
  for (int k = 0; k < static_cast<int>(along.size()); ++k) {
    if (along[static_cast<std::size_t>(k)] > best_dot) {
      best = k;
      best_dot = along[static_cast<std::size_t>(k)];
    }
  }
  return best;
}

bool pull_tips_into_ungraspable(const World& world, const ObjectModel& object, const Vec3& d) {
  const Vec2 along(d.x(), d.y());
  const Vec2 across(-d.y(), d.x());
  const double height = object.top_z - object.bottom_z;
  const bool tips =
      height > world.actions.pull_height_ratio * extent_along(object.footprint, along);
  const double fits = max_grasp_width(world.scene->gripper);
  return tips && height > fits && extent_along(object.footprint, across) > fits;
}

bool pull_direction(const World& world, int o, int k) {
  const ObjectModel& object = world.objects[o];
  return world.actions.graspable_pulls && world.supports[o].empty() && world.loads[o].empty() &&
         k == towards_base(object, world.scene->robot.X_WB.translation()) &&
         !pull_tips_into_ungraspable(world, object, object.push_directions_W[k]);
}

PushOption compute_push(const World& world, int o, int k) {
  PushOption push = scan_push(world, o, k, false);
  if (!pull_direction(world, o, k)) return push;
  PushOption pull = scan_push(world, o, k, true);
  // The pull only where it meets fewer objects: the push otherwise. (Also where it meets as
  // many at a lower cost made many pushes cheaper, and the 30-object searches ran out of time.)
  const bool better =
      pull.offered && (!push.offered || pull.blockers.size() < push.blockers.size());
  return better ? pull : push;
}

struct PushProbe::Impl {
  Impl(const World& world_of, int object, int k, bool pull)
      : world(world_of), o(object), setup(push_setup(world_of, object, k, pull ? Mover::Pull : Mover::Push)) {
    if (setup.lengths.empty()) return;
    reach = push_reach(world, o, setup);
    neighbours = push_neighbours(world, o, setup);
    scan.emplace(world, o, k, setup.gripper_start, setup.lengths);
  }
  /// o translated to candidate j (built once: every neighbour's candidates ask for it).
  const Body& moved(int j) {
    auto [it, inserted] = moved_.try_emplace(j);
    if (inserted) {
      const Vec3 v = scan->length(j) * setup.push.direction_W;
      it->second = Body{world.objects[o].solid.translated(v), world.bounds[o].translated(v)};
    }
    return it->second;
  }
  bool blocks(int j, const GripperBody& gripper, int part) {
    const scene::PlanningParameters& planning = world.planning();
    return blocks_part(moved(j), gripper.parts[part], planning.grasp_clearance,
                       planning.contact_tolerance);
  }

  const World& world;
  int o;
  PushSetup setup;  ///< scan refers to its gripper_start: Impl is never moved
  PushReach reach;
  std::vector<int> neighbours;
  std::optional<PushScan> scan;
  std::unordered_map<int, Body> moved_;
};

PushProbe::PushProbe(const World& world, int o, int k, bool pull)
    : impl_(std::make_unique<Impl>(world, o, k, pull)) {}
PushProbe::~PushProbe() = default;

int PushProbe::size() const { return impl_->scan ? impl_->scan->size() : 0; }
double PushProbe::length(int j) const { return impl_->scan->length(j); }

int PushProbe::first_clear_of(const GripperBody& gripper) {
  if (!impl_->scan) return 0;
  const int size = impl_->scan->size();
  // Each part's obstruction holds on one interval of lengths (as obstruction_end's): leave the
  // interval of every part in the way, in turn; a part left behind is never met again. The
  // same test as obstructs(), on o moved once per candidate.
  for (int j = 0; j < size;) {
    int part = -1;
    for (int p = 0; p < kGripperParts && part < 0; ++p) {
      if (impl_->blocks(j, gripper, p)) part = p;
    }
    if (part < 0) return j;
    j = interval_end([&](int k) { return impl_->blocks(k, gripper, part); }, j, size);
  }
  return size;
}

SolidRef PushProbe::moved(int j) { return impl_->moved(j); }

namespace {
// Whether boxes a and b come within `reach` of each other along every axis (a NaN bound counts
// as near, as in World::near).
bool within_per_axis(const Aabb& a, const Aabb& b, double reach) {
  for (int axis = 0; axis < 3; ++axis) {
    if (a.min_W[axis] > b.max_W[axis] + reach || b.min_W[axis] > a.max_W[axis] + reach) return false;
  }
  return true;
}
}  // namespace

bool PushProbe::sweep_may_reach(const Aabb& box, int j) const {
  const PushScan& scan = *impl_->scan;
  Aabb region = scan.object_sweep_bounds(j);
  for (int p = 0; p < kGripperParts; ++p) region = region.merged(scan.part_sweep_bounds(j, p));
  // push_reach's margin covers every test of the push; the slack, the rounding of the bounds of
  // translated and swept solids.
  return within_per_axis(box, region, impl_->reach.margin + kReuseSlack);
}

bool PushProbe::moved_may_reach(const Aabb& box, int j) const {
  const scene::PlanningParameters& planning = impl_->world.planning();
  const Aabb moved = impl_->world.bounds[impl_->o].translated(
      impl_->scan->length(j) * impl_->setup.push.direction_W);
  const double reach = std::max(planning.grasp_clearance, 0.0) +
                       std::max(-planning.contact_tolerance, 0.0) + kReuseSlack;
  return within_per_axis(box, moved, reach);
}

bool PushProbe::meets_anything(int j) {
  return std::any_of(impl_->neighbours.begin(), impl_->neighbours.end(),
                     [&](int b) { return impl_->scan->met(b, j); });
}

std::vector<int> PushProbe::met_at(int j) {
  std::vector<int> out;
  for (const int b : impl_->neighbours) {
    if (impl_->scan->met(b, j)) out.push_back(b);
  }
  return out;
}

PushOption PushProbe::push_at(int j) {
  PushOption push = impl_->setup.push;
  push.offered = true;
  push.reason.clear();
  push.length = impl_->scan->length(j);
  push.blockers = met_at(j);
  IndexSet ignored = impl_->setup.excluded;  // excluded ∪ blockers, as compute_push's
  for (const int b : push.blockers) ignored.insert(b);
  push.d_min = least_clearance(impl_->world, *impl_->scan, j, impl_->neighbours, ignored);
  push.cost = push_cost(push.d_min, impl_->world.planning());
  return push;
}

namespace {

// o and its open gripper (at the grasp pose) translated by every candidate length in
// [first, last]: the union of what the clear-test of those candidates consults (built lazily).
class CandidateSweeps {
 public:
  CandidateSweeps(const World& world, int o, const Vec3& d, double first, double last)
      : world_(world), o_(o), start_(first * d), v_((last - first) * d) {}

  Aabb object_bounds() const { return world_.bounds[o_].translated(start_).swept(v_); }
  const geometry::ConvexSolid& object() {
    if (!object_) object_ = world_.objects[o_].solid.translated(start_).swept(v_);
    return *object_;
  }
  Aabb grasp_bounds(int p) const {
    return world_.grasp_grippers[o_].parts[p].bounds.translated(start_).swept(v_);
  }
  const geometry::ConvexSolid& grasp(int p) {
    if (!grasp_[p]) {
      grasp_[p] = world_.grasp_grippers[o_].parts[p].solid.translated(start_).swept(v_);
    }
    return *grasp_[p];
  }

 private:
  const World& world_;
  int o_;
  Vec3 start_;
  Vec3 v_;
  std::optional<geometry::ConvexSolid> object_;
  std::array<std::optional<geometry::ConvexSolid>, kGripperParts> grasp_;
};

}  // namespace

ReusedPush reuse_push(const World& world, int o, int k, const PushOption& before,
                      const std::vector<int>& new_index,
                      const std::vector<ChangedObject>& changed) {
  ReusedPush result{PushReuse::Keep, before};
  PushOption& push = result.push;
  push.blockers.clear();
  for (const int b : before.blockers) {
    if (new_index[b] >= 0) push.blockers.push_back(new_index[b]);
  }
  const PushSetup setup = push_setup(world, o, k);
  if (setup.lengths.empty()) return result;  // decided by o alone
  const scene::PlanningParameters& planning = world.planning();
  const std::vector<double>& lengths = setup.lengths;
  const int last = static_cast<int>(lengths.size()) - 1;
  int found = last;
  if (before.offered) {
    found = static_cast<int>(std::lower_bound(lengths.begin(), lengths.end(), before.length) -
                             lengths.begin());
    if (found > last || lengths[found] != before.length) return {PushReuse::Rescan, before};
  }

  // The scan reaches a neighbour b only through (1) the clear-test of each candidate up to the
  // one found (the last one when none was): b too close to o's grasp moved there, or o moved
  // there too close to b's grasp — an obstruction; (2) whether b is met at the candidate found
  // (a blocker); (3) d_min. If no changed object obstructs any of those candidates, the scan
  // takes the same path: what it found before, it finds again. For an object as it was, the
  // candidates before the one found suffice (at that one it obstructed only if it was met, so a
  // blocker, and a removed blocker is simply no longer one); an object as it is must not
  // obstruct that one either. With the fixed-length push there is no clear-test.
  const double tolerance = planning.contact_tolerance - kReuseSlack;
  const double clearance = planning.grasp_clearance + kReuseSlack;
  auto may_be_too_close = [&](const SolidRef& a, const Aabb& b_bounds, auto&& b_solid) {
    if (planning.grasp_clearance <= 0) {
      return may_penetrate(a.bounds, b_bounds, tolerance) &&
             geometry::penetrates(*a.solid, b_solid(), tolerance);
    }
    return lower_bound_distance(a.bounds, b_bounds) < clearance &&
           geometry::distance(*a.solid, b_solid()) < clearance;
  };
  const Vec3 d = setup.push.direction_W;
  const bool graspable = world.grasps[o].graspable;
  const bool tests_clear = !planning.fixed_length_push;
  const int removal_last = before.offered ? found - 1 : last;
  std::optional<CandidateSweeps> removal_sweeps, addition_sweeps;
  if (tests_clear && removal_last >= 0) {
    removal_sweeps.emplace(world, o, d, lengths.front(), lengths[removal_last]);
  }
  if (tests_clear) addition_sweeps.emplace(world, o, d, lengths.front(), lengths[found]);
  auto may_obstruct = [&](const ChangedObject& c, CandidateSweeps& sweeps) {
    for (int p = 0; p < kGripperParts; ++p) {
      if (graspable && may_be_too_close(c.body, sweeps.grasp_bounds(p), [&]() -> auto& {
            return sweeps.grasp(p);
          })) {
        return true;
      }
      if (c.grasp && may_be_too_close(c.grasp->parts[p], sweeps.object_bounds(), [&]() -> auto& {
            return sweeps.object();
          })) {
        return true;
      }
    }
    return false;
  };

  // The candidate found, as compute_push sees it (the same solids, the same queries); built
  // when first needed.
  std::optional<PushScan> scan_storage;
  auto scan = [&]() -> PushScan& {
    if (!scan_storage) scan_storage.emplace(world, o, k, setup.gripper_start, lengths);
    return *scan_storage;
  };
  IndexSet ignored = setup.excluded;
  bool measure = false;
  for (const ChangedObject& c : changed) {
    std::optional<CandidateSweeps>& sweeps = c.as_it_was ? removal_sweeps : addition_sweeps;
    if (sweeps && may_obstruct(c, *sweeps)) return {PushReuse::Rescan, before};
    if (!before.offered) continue;
    bool candidate = true;  // for d_min
    if (c.as_it_was) {
      candidate = !std::binary_search(before.blockers.begin(), before.blockers.end(), c.index);
    } else if (scan().met(c.index, found)) {
      push.blockers.push_back(c.index);
      ignored.insert(c.index);
      candidate = false;
    }
    // Nearer than n, it may be the least clearance (or have been it): least_clearance's own
    // query on the same solids decides.
    for (int p = 0; p < kGripperParts && candidate && !measure; ++p) {
      measure = lower_bound_distance(c.body.bounds, scan().part_sweep_bounds(found, p)) <
                    planning.safe_distance &&
                geometry::distance(*c.body.solid, scan().part_sweep(found, p).solid) <
                    planning.safe_distance;
    }
  }
  std::sort(push.blockers.begin(), push.blockers.end());
  if (!measure) return result;
  for (const int b : push.blockers) ignored.insert(b);
  push.d_min = least_clearance(world, scan(), found, push_neighbours(world, o, setup), ignored);
  push.cost = push_cost(push.d_min, planning);
  result.how = PushReuse::MeasureClearance;
  return result;
}

}  // namespace internal
}  // namespace tabula::predicates
