#include "tabula/predicates/predicates.hpp"

#include <algorithm>
#include <bit>
#include <iterator>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "tabula/predicates/grasp.hpp"
#include "tabula/predicates/gripper.hpp"
#include "tabula/predicates/internal/world.hpp"
#include "tabula/predicates/object_model.hpp"
#include "tabula/predicates/room_push.hpp"

namespace tabula::predicates {

Cost push_cost(double d_min, const scene::PlanningParameters& parameters) {
  if (!(d_min < parameters.safe_distance)) return 1;  // also +∞ (nothing near)
  const double clearance = std::max(d_min, 0.0);
  const double cost =
      std::ceil(std::exp(parameters.cost_gain * (parameters.safe_distance - clearance)));
  if (!(cost < static_cast<double>(kMaxPushCost))) return kMaxPushCost;  // also NaN
  return static_cast<Cost>(cost);  // ≥ 0: a ceiling of an exponential
}

namespace internal {

int closing_axis_index(const ObjectModel& object, const geometry::Pose& X_WG) {
  const double along_d1 = std::abs(X_WG.linear().col(0).dot(object.push_directions_W[0]));
  return along_d1 > std::sqrt(0.5) ? 0 : 1;
}

namespace {
/// Slack of a near() query, relative to its coordinates' magnitude (rounding is ~1e-16 of them).
constexpr double kRelativeSlack = 1e-9;
/// Grid cells in SpatialGrid::cell_size_for sizes: a query (a push swept over its scan, a grasp
/// with its clearance) reaches well beyond one object, and cells twice as large halve the time
/// of the queries (measured on 20,000 objects apart: 1.8% → 0.9% of a `tabula plan` run).
constexpr double kGridCellScale = 2;

/// The x-y extent of a box.
geometry::Rect2 xy_rect(const Aabb& box) {
  return {box.min_W.head<2>(), box.max_W.head<2>()};
}
}  // namespace

std::vector<int> World::near(const Aabb& box, double margin) const {
  const double slack =
      kRelativeSlack * (1 + std::max({std::abs(box.min_W.x()), std::abs(box.max_W.x()),
                                      std::abs(box.min_W.y()), std::abs(box.max_W.y())}));
  const double reach = std::max(margin, 0.0) + slack;
  const geometry::Vec2 pad(reach, reach);
  const geometry::Rect2 rect = xy_rect(box);
  return grid.query({rect.min - pad, rect.max + pad});
}

std::vector<int> World::stack_partners(int o) const {
  std::vector<int> partners = supports[o];
  partners.insert(partners.end(), loads[o].begin(), loads[o].end());
  std::sort(partners.begin(), partners.end());
  partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
  return partners;
}

World build_world(const scene::Scene& scene, const ActionModel& actions,
                  const std::vector<const ObjectModel*>& known_models) {
  World world;
  world.scene = &scene;
  world.actions = actions;
  const int n = static_cast<int>(scene.objects.size());
  world.objects.reserve(n);
  for (int i = 0; i < n; ++i) {
    const bool known = i < static_cast<int>(known_models.size()) && known_models[i] != nullptr;
    world.objects.push_back(known ? *known_models[i]
                                  : make_object_model(scene.objects[i], actions.push_directions));
    world.bounds.push_back(Aabb::of(world.objects.back().solid));
  }
  for (int o = 0; o < n; ++o) {
    const ObjectModel& object = world.objects[o];
    GripperShapes shapes = gripper_shapes_of(object, scene.gripper);
    std::vector<GraspOption> candidates =
        grasp_candidates_of(object, scene.gripper, scene.planning, actions);
    world.grasps.push_back(std::move(candidates.front()));
    world.grasp_grippers.push_back(
        open_gripper_of(object, world.grasps.back(), shapes, scene.gripper));
    world.more_grasps.emplace_back(std::make_move_iterator(candidates.begin() + 1),
                                   std::make_move_iterator(candidates.end()));
    world.more_grasp_grippers.emplace_back();
    for (const GraspOption& candidate : world.more_grasps.back()) {
      world.more_grasp_grippers.back().push_back(
          open_gripper_of(object, candidate, shapes, scene.gripper));
    }
    world.gripper_shapes.push_back(std::move(shapes));
    world.reach_bounds.push_back(world.grasps.back().graspable
                                     ? world.bounds[o].merged(world.grasp_grippers.back().bounds)
                                     : world.bounds[o]);
  }
  std::vector<geometry::Rect2> reach_rects;
  reach_rects.reserve(world.reach_bounds.size());
  for (const Aabb& box : world.reach_bounds) reach_rects.push_back(xy_rect(box));
  world.grid = geometry::SpatialGrid(reach_rects, kGridCellScale);
  // on(a, b) needs footprints that overlap (an area > 0): b's bounds overlap a's in x-y.
  world.supports.resize(n);
  world.loads.resize(n);
  for (int a = 0; a < n; ++a) {
    for (const int b : world.near(world.bounds[a], 0)) {
      if (a != b && rests_on(world.objects[a], world.objects[b], scene.planning)) {
        world.supports[a].push_back(b);
        world.loads[b].push_back(a);
      }
    }
  }
  if (actions.tilted_grasps) {
    for (int o = 0; o < n; ++o) add_tilted_grasps(world, o);
  }
  return world;
}

void add_tilted_grasps(World& world, int o) {
  if (!world.grasps[o].graspable) return;
  const scene::Scene& scene = *world.scene;
  const scene::PlanningParameters& planning = scene.planning;
  const geometry::Vec3 p_WB = scene.robot.X_WB.translation();
  // Lower than this a gripper part would meet the table (the brief's contact margin above it).
  const double lowest_z = scene.table.top_z() + planning.contact_tolerance;
  std::vector<const GraspOption*> vertical = {&world.grasps[o]};
  for (const GraspOption& candidate : world.more_grasps[o]) vertical.push_back(&candidate);
  std::vector<GraspOption> tilted;
  std::vector<GripperBody> grippers;
  for (const GraspOption* candidate : vertical) {
    for (const double angle : kTiltAngles) {
      const std::optional<geometry::Pose> X_WG = tilted_pose(candidate->X_WG, p_WB, angle);
      if (!X_WG) continue;
      GripperBody gripper = GripperBody::of(gripper_solids(scene.gripper, *X_WG,
                                                           scene.gripper.opening));
      if (gripper.bounds.min_W.z() < lowest_z) continue;
      const bool meets_support =
          std::any_of(world.supports[o].begin(), world.supports[o].end(), [&](int b) {
            return std::any_of(gripper.parts.begin(), gripper.parts.end(), [&](const Body& part) {
              return meets(world.body(b), part, planning.contact_tolerance);
            });
          });
      if (meets_support) continue;
      GraspOption option;
      option.graspable = true;
      option.width = candidate->width;
      option.X_WG = *X_WG;
      tilted.push_back(std::move(option));
      grippers.push_back(std::move(gripper));
    }
  }
  for (std::size_t g = 0; g < tilted.size(); ++g) {
    world.more_grasps[o].push_back(std::move(tilted[g]));
    world.more_grasp_grippers[o].push_back(std::move(grippers[g]));
  }
}

GripperShapes gripper_shapes_of(const ObjectModel& object,
                                const scene::GripperParameters& gripper) {
  GripperShapes shapes;
  const int axes = static_cast<int>(object.push_directions_W.size()) / kDirectionsPerAxis;
  for (int axis = 0; axis < axes; ++axis) {
    const geometry::Pose X_WG = pointing_down_pose(
        object.solid.centroid(), object.push_directions_W[kDirectionsPerAxis * axis]);
    const GripperParts closed = gripper_parts(gripper, X_WG, gripper.closed_opening);
    shapes.finger.push_back(ReferenceBox::of(closed[0]));
    shapes.closed_palm.push_back(ReferenceBox::of(closed[2]));
  }
  return shapes;
}

GripperBody open_gripper_of(const ObjectModel& object, const GraspOption& grasp,
                            const GripperShapes& shapes, const scene::GripperParameters& gripper) {
  const GripperParts open = gripper_parts(gripper, grasp.X_WG, gripper.opening);
  const ReferenceBox& finger = shapes.finger[closing_axis_index(object, grasp.X_WG)];
  return GripperBody::of(
      {finger.at(open[0]), finger.at(open[1]), geometry::make_box(open[2].size, open[2].X_WP)});
}

bool meets(const SolidRef& a, const SolidRef& b, double tolerance) {
  if (!may_penetrate(a.bounds, b.bounds, tolerance)) return false;
  return geometry::penetrates(*a.solid, *b.solid, tolerance);
}

bool blocks_part(const SolidRef& a, const SolidRef& part, double clearance, double tolerance) {
  if (clearance <= 0) return meets(a, part, tolerance);
  // Meeting the part implies distance 0 < clearance, so the distance alone decides.
  return lower_bound_distance(a.bounds, part.bounds) < clearance &&
         geometry::closer_than(*a.solid, *part.solid, clearance);
}

bool blocks_gripper(const SolidRef& a, const GripperBody& gripper, double clearance,
                    double tolerance) {
  return std::any_of(gripper.parts.begin(), gripper.parts.end(),
                     [&](const Body& part) { return blocks_part(a, part, clearance, tolerance); });
}

}  // namespace internal

namespace {

// The state of a world whose grasp blockers and pushes are known.
// Blockers of each object's grasp candidates after the first, per object and candidate.
using MoreBlockers = std::vector<std::vector<std::vector<int>>>;

MoreBlockers more_grasp_blockers(const internal::World& world) {
  const int n = static_cast<int>(world.objects.size());
  MoreBlockers blockers(n);
  for (int o = 0; o < n; ++o) {
    for (std::size_t g = 0; g < world.more_grasps[o].size(); ++g) {
      blockers[o].push_back(internal::grasp_blockers_at(world, o, world.more_grasps[o][g],
                                                        world.more_grasp_grippers[o][g]));
    }
  }
  return blockers;
}

SymbolicState finish(internal::World& world, std::vector<std::vector<int>> grasp_blockers,
                     MoreBlockers more_blockers, std::vector<PerDirection<PushOption>> pushes,
                     const internal::AsideReuse* reuse = nullptr,
                     UpdateStatistics* aside_counts = nullptr) {
  const int n = static_cast<int>(world.objects.size());
  for (int o = 0; o < n; ++o) world.grasps[o].blockers = std::move(grasp_blockers[o]);
  for (int o = 0; o < n; ++o) {
    for (std::size_t g = 0; g < world.more_grasps[o].size(); ++g) {
      world.more_grasps[o][g].blockers = std::move(more_blockers[o][g]);
    }
  }
  SymbolicState state;
  state.actions = world.actions;
  // From the world's blockers in both compute_predicates and update_predicates (which keeps
  // those whose every query has the same operands), so the two agree bit for bit.
  if (world.actions.aside_pushes()) {
    internal::AsidePushes aside = internal::aside_pushes(world, reuse, aside_counts);
    state.aside_pushes = std::move(aside.pushes);
    state.aside_scans = std::move(aside.scans);
  }
  state.pushes = std::move(pushes);
  for (int a = 0; a < n; ++a) {
    for (const int b : world.supports[a]) state.on.emplace_back(a, b);
  }
  state.objects = std::move(world.objects);
  state.grasps = std::move(world.grasps);
  state.more_grasps = std::move(world.more_grasps);
  return state;
}

}  // namespace

SymbolicState compute_predicates(const scene::Scene& scene, const ActionModel& actions) {
  if (const std::string problem = validate(actions); !problem.empty()) {
    throw std::invalid_argument("action model: " + problem);
  }
  internal::World world = internal::build_world(scene, actions);
  const int n = static_cast<int>(world.objects.size());
  const int directions = actions.push_directions;
  std::vector<std::vector<int>> grasp_blockers(n);
  for (int o = 0; o < n; ++o) grasp_blockers[o] = internal::grasp_blockers(world, o);
  std::vector<PerDirection<PushOption>> pushes(n, PerDirection<PushOption>(directions));
  for (int o = 0; o < n; ++o) {
    for (int k = 0; k < directions; ++k) pushes[o][k] = internal::compute_push(world, o, k);
  }
  MoreBlockers more_blockers = more_grasp_blockers(world);
  return finish(world, std::move(grasp_blockers), std::move(more_blockers), std::move(pushes));
}

namespace {

using internal::Aabb;

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
template <class Matrix>
bool same_bits(const Matrix& a, const Matrix& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (!same_bits(a.data()[i], b.data()[i])) return false;
  }
  return true;
}

// Everything compute_predicates reads besides the objects. A field added to these structs must
// be compared here too: the sizes catch the addition.
static_assert(sizeof(scene::PlanningParameters) == 12 * sizeof(double),
              "a planning parameter was added: compare it in same_parameters");
static_assert(sizeof(scene::GripperParameters) == sizeof(std::string) + 7 * sizeof(double),
              "a gripper parameter was added: compare it in same_parameters");
bool same_parameters(const scene::Scene& a, const scene::Scene& b) {
  const scene::PlanningParameters& p = a.planning;
  const scene::PlanningParameters& q = b.planning;
  const scene::GripperParameters& g = a.gripper;
  const scene::GripperParameters& h = b.gripper;
  return same_bits(a.table.X_WT.matrix(), b.table.X_WT.matrix()) &&
         same_bits(a.table.size, b.table.size) &&
         same_bits(p.contact_tolerance, q.contact_tolerance) &&
         same_bits(p.grasp_clearance, q.grasp_clearance) &&
         same_bits(p.grasp_depth, q.grasp_depth) && same_bits(p.push_backoff, q.push_backoff) &&
         same_bits(p.push_gap, q.push_gap) &&
         same_bits(p.push_tip_clearance, q.push_tip_clearance) &&
         same_bits(p.push_below_top, q.push_below_top) && same_bits(p.min_push, q.min_push) &&
         same_bits(p.max_push, q.max_push) && p.fixed_length_push == q.fixed_length_push &&
         same_bits(p.cost_gain, q.cost_gain) && same_bits(p.safe_distance, q.safe_distance) &&
         same_bits(g.opening, h.opening) && same_bits(g.closed_opening, h.closed_opening) &&
         same_bits(g.finger_width, h.finger_width) && same_bits(g.finger_depth, h.finger_depth) &&
         same_bits(g.finger_length, h.finger_length) && same_bits(g.palm_height, h.palm_height) &&
         same_bits(g.width_margin, h.width_margin);
}

bool same_object(const scene::SceneObject& a, const scene::SceneObject& b) {
  const scene::Shape& s = a.shape;
  const scene::Shape& t = b.shape;
  if (a.id != b.id || s.kind != t.kind || !same_bits(s.size, t.size) ||
      !same_bits(s.radius, t.radius) || !same_bits(s.height, t.height) ||
      s.vertices_O.size() != t.vertices_O.size() || !same_bits(a.X_WO.matrix(), b.X_WO.matrix())) {
    return false;
  }
  for (std::size_t i = 0; i < s.vertices_O.size(); ++i) {
    if (!same_bits(s.vertices_O[i], t.vertices_O[i])) return false;
  }
  return true;
}

// Index of each id, or nothing when an id repeats.
std::optional<std::map<std::string, int>> index_by_id(const scene::Scene& scene) {
  std::map<std::string, int> index;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    if (!index.emplace(scene.objects[i].id, i).second) return std::nullopt;
  }
  return index;
}

}  // namespace

SymbolicState update_predicates(const scene::Scene& scene, const scene::Scene& previous_scene,
                                const SymbolicState& previous, UpdateStatistics* statistics) {
  return update_predicates(scene, previous_scene, previous, ActionModel::paper(), statistics);
}

SymbolicState update_predicates(const scene::Scene& scene, const scene::Scene& previous_scene,
                                const SymbolicState& previous, const ActionModel& actions,
                                UpdateStatistics* statistics) {
  const int directions = actions.push_directions;
  const int n = static_cast<int>(scene.objects.size());
  const int m = static_cast<int>(previous_scene.objects.size());
  const std::size_t previous_size = previous.objects.size();
  if (static_cast<int>(previous_size) != m || previous.grasps.size() != previous_size ||
      previous.pushes.size() != previous_size ||
      (previous.actions == actions && previous.more_grasps.size() != previous_size)) {
    throw std::invalid_argument("update_predicates: the previous state has " +
                                std::to_string(previous.objects.size()) +
                                " objects, the previous scene " + std::to_string(m));
  }
  for (int j = 0; j < m; ++j) {
    if (previous.objects[j].id != previous_scene.objects[j].id) {
      throw std::invalid_argument("update_predicates: previous state object " + std::to_string(j) +
                                  " is \"" + previous.objects[j].id +
                                  "\", the previous scene's \"" + previous_scene.objects[j].id +
                                  "\"");
    }
  }
  UpdateStatistics counts;
  auto from_scratch = [&] {
    counts = UpdateStatistics{n, directions * n, 0, true};
    if (statistics) *statistics = counts;
    return compute_predicates(scene, actions);
  };
  const auto new_index = index_by_id(scene);
  const auto old_index = index_by_id(previous_scene);
  if (!(previous.actions == actions) || !same_parameters(scene, previous_scene) || !new_index ||
      !old_index) {
    return from_scratch();
  }

  // Match by id. Reuse relies on the unchanged objects keeping their relative order: ties
  // between them are broken by index in the scan, as in the previous computation.
  std::vector<int> old_of(n, -1), new_of(m, -1);
  std::vector<char> unchanged(n, 0);
  int last_unchanged_old = -1;
  for (int i = 0; i < n; ++i) {
    const auto found = old_index->find(scene.objects[i].id);
    if (found == old_index->end()) continue;
    old_of[i] = found->second;
    new_of[found->second] = i;
    unchanged[i] = same_object(scene.objects[i], previous_scene.objects[found->second]);
    if (unchanged[i]) {
      if (found->second < last_unchanged_old) return from_scratch();
      last_unchanged_old = found->second;
    }
  }
  auto kept = [&](int old) { return new_of[old] >= 0 && unchanged[new_of[old]]; };
  std::vector<int> kept_as(m, -1);  // the new index of each unchanged object
  for (int j = 0; j < m; ++j) {
    if (kept(j)) kept_as[j] = new_of[j];
  }

  std::vector<const ObjectModel*> known_models(n, nullptr);
  for (int i = 0; i < n; ++i) {
    if (unchanged[i]) known_models[i] = &previous.objects[old_of[i]];
  }
  internal::World world = internal::build_world(scene, actions, known_models);

  // Every changed object, as it was (gone or moved) and as it is (new or moved).
  std::vector<internal::GripperBody> old_grippers;
  old_grippers.reserve(m);  // no reallocation: `changed` points into it
  std::vector<internal::ChangedObject> changed;
  for (int j = 0; j < m; ++j) {
    if (kept(j)) continue;
    const ObjectModel& model = previous.objects[j];
    internal::ChangedObject c{{&model.solid, Aabb::of(model.solid)}, nullptr, j, true};
    if (previous.grasps[j].graspable) {
      old_grippers.push_back(internal::open_gripper_of(
          model, previous.grasps[j], internal::gripper_shapes_of(model, scene.gripper),
          scene.gripper));
      c.grasp = &old_grippers.back();
    }
    changed.push_back(c);
  }
  std::vector<int> changed_now;
  for (int i = 0; i < n; ++i) {
    if (unchanged[i]) continue;
    changed_now.push_back(i);
    changed.push_back(
        {world.body(i), world.grasps[i].graspable ? &world.grasp_grippers[i] : nullptr, i, false});
  }

  // Grasp blockers: an unchanged pair keeps its answer; pairs with a changed object are tested.
  std::vector<std::vector<int>> grasp_blockers(n);
  for (int o = 0; o < n; ++o) {
    if (!unchanged[o]) {
      grasp_blockers[o] = internal::grasp_blockers(world, o);
      ++counts.grasps_recomputed;
      continue;
    }
    if (!world.grasps[o].graspable) continue;
    std::vector<int>& blockers = grasp_blockers[o];
    for (const int old : previous.grasps[old_of[o]].blockers) {
      if (kept(old)) blockers.push_back(new_of[old]);
    }
    for (const int c : changed_now) {
      if (internal::blocks_grasp(world, o, c)) blockers.push_back(c);
    }
    std::sort(blockers.begin(), blockers.end());
  }
  // The same for the other grasp candidates. An unchanged object has the same vertical
  // candidates; its tilted ones depend on its supports and the robot base too, so they are
  // compared (and all recomputed when they differ).
  auto same_candidates = [&](int o) {
    const std::vector<GraspOption>& before = previous.more_grasps[old_of[o]];
    const std::vector<GraspOption>& now = world.more_grasps[o];
    if (before.size() != now.size()) return false;
    for (std::size_t g = 0; g < now.size(); ++g) {
      if (!(before[g].X_WG.matrix() == now[g].X_WG.matrix())) return false;
    }
    return true;
  };
  MoreBlockers more_blockers(n);
  for (int o = 0; o < n; ++o) {
    const std::vector<GraspOption>& candidates = world.more_grasps[o];
    for (std::size_t g = 0; g < candidates.size(); ++g) {
      const internal::GripperBody& gripper = world.more_grasp_grippers[o][g];
      if (!unchanged[o] || !same_candidates(o)) {
        more_blockers[o].push_back(internal::grasp_blockers_at(world, o, candidates[g], gripper));
        continue;
      }
      std::vector<int> blockers;
      for (const int old : previous.more_grasps[old_of[o]][g].blockers) {
        if (kept(old)) blockers.push_back(new_of[old]);
      }
      for (const int c : changed_now) {
        if (internal::blocks_grasp_at(world, o, candidates[g], gripper, c)) blockers.push_back(c);
      }
      std::sort(blockers.begin(), blockers.end());
      more_blockers[o].push_back(std::move(blockers));
    }
  }

  // The previous stack partners, to see whether an unchanged object's have changed.
  std::vector<std::vector<int>> old_partners(m);
  for (const auto& [a, b] : previous.on) {
    old_partners[a].push_back(b);
    old_partners[b].push_back(a);
  }
  for (std::vector<int>& partners : old_partners) {
    std::sort(partners.begin(), partners.end());
    partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
  }

  std::vector<PerDirection<PushOption>> pushes(n, PerDirection<PushOption>(directions));
  std::vector<char> push_rescan(n, 0);
  for (int o = 0; o < n; ++o) {
    bool rescan = !unchanged[o];
    if (!rescan) {
      // The same partners, all unchanged (the order is kept, so the lists compare directly).
      std::vector<int> partners_before;
      for (const int partner : world.stack_partners(o)) {
        partners_before.push_back(unchanged[partner] ? old_of[partner] : -1);
      }
      rescan = partners_before != old_partners[old_of[o]];
    }
    push_rescan[o] = rescan;
    for (int k = 0; k < directions; ++k) {
      using internal::PushReuse;
      internal::ReusedPush reused{PushReuse::Rescan, {}};
      if (!rescan && !internal::pull_direction(world, o, k)) {
        reused = internal::reuse_push(world, o, k, previous.pushes[old_of[o]][k], kept_as,
                                      changed);
      }
      if (reused.how == PushReuse::Rescan) {
        pushes[o][k] = internal::compute_push(world, o, k);
        ++counts.pushes_recomputed;
        continue;
      }
      pushes[o][k] = std::move(reused.push);
      counts.clearances_recomputed += reused.how == PushReuse::MeasureClearance;
    }
  }
  // Pushes aside: what the search found for kept objects and candidates, where no changed
  // object comes near (room_push.hpp).
  internal::AsideReuse aside;
  aside.previous = &previous;
  aside.old_of.assign(n, -1);
  aside.same_partners.assign(n, 0);
  if (actions.aside_pushes()) {
    const scene::GripperParameters& gripper = scene.gripper;
    auto add_grippers = [&](const std::vector<GraspOption>& candidates) {
      for (const GraspOption& candidate : candidates) {
        if (!candidate.graspable) continue;
        std::optional<Aabb> bounds;
        for (const GripperPart& part : gripper_parts(gripper, candidate.X_WG, gripper.opening)) {
          const Aabb box = Aabb::of_box(part.size, part.X_WP);
          bounds = bounds ? bounds->merged(box) : box;
        }
        aside.changed_grippers.push_back(*bounds);
      }
    };
    for (int j = 0; j < m; ++j) {
      if (kept(j) && same_candidates(new_of[j])) continue;
      if (!kept(j)) aside.changed_bodies.push_back(Aabb::of(previous.objects[j].solid));
      add_grippers({previous.grasps[j]});
      add_grippers(previous.more_grasps[j]);
    }
    for (int i = 0; i < n; ++i) {
      if (unchanged[i] && same_candidates(i)) {
        aside.old_of[i] = old_of[i];
        aside.same_partners[i] = !push_rescan[i];
        continue;
      }
      if (!unchanged[i]) aside.changed_bodies.push_back(world.bounds[i]);
      add_grippers({world.grasps[i]});
      add_grippers(world.more_grasps[i]);
    }
  }
  SymbolicState state = finish(world, std::move(grasp_blockers), std::move(more_blockers),
                               std::move(pushes), &aside, &counts);
  if (statistics) *statistics = counts;
  return state;
}

}  // namespace tabula::predicates
