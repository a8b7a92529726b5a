#include "tabula/predicates/room_push.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>
#include <utility>

#include "tabula/predicates/object_model.hpp"

namespace tabula::predicates::internal {
namespace {

using geometry::Vec2;
using geometry::Vec3;
using Candidate = std::pair<int, int>;  // (object, grasp candidate), 0-based

const GraspOption& candidate_of(const World& world, int o, int g) {
  return g == 0 ? world.grasps[o] : world.more_grasps[o][static_cast<std::size_t>(g - 1)];
}
const GripperBody& gripper_of(const World& world, int o, int g) {
  return g == 0 ? world.grasp_grippers[o] : world.more_grasp_grippers[o][static_cast<std::size_t>(g - 1)];
}
int candidates_of(const World& world, int o) {
  return 1 + static_cast<int>(world.more_grasps[o].size());
}

// Where the graspable candidates of each object are: a broadphase for blocks_another_grasp (the
// world's grid holds only the first candidate's gripper, World::reach_bounds).
class CandidateGrid {
 public:
  explicit CandidateGrid(const World& world) {
    const int n = static_cast<int>(world.objects.size());
    std::vector<geometry::Rect2> rects;
    std::vector<int> ids;
    for (int b = 0; b < n; ++b) {
      std::optional<Aabb> bounds;
      for (int g = 0; g < candidates_of(world, b); ++g) {
        if (!candidate_of(world, b, g).graspable) continue;
        const Aabb& part = gripper_of(world, b, g).bounds;
        bounds = bounds ? bounds->merged(part) : part;
      }
      if (!bounds) continue;
      rects.push_back({bounds->min_W.head<2>(), bounds->max_W.head<2>()});
      ids.push_back(b);
    }
    grid_ = geometry::SpatialGrid(geometry::SpatialGrid::cell_size_for(rects));
    for (std::size_t i = 0; i < ids.size(); ++i) grid_.insert(ids[i], rects[i]);
  }
  /// Every object with a graspable candidate whose gripper may come within `margin` of `box`
  /// (in x and y, with slack for rounding: only ever more than blocks_part can find), ascending.
  std::vector<int> near(const Aabb& box, double margin) const {
    const double slack =
        kRelativeSlack * (1 + std::max({std::abs(box.min_W.x()), std::abs(box.max_W.x()),
                                        std::abs(box.min_W.y()), std::abs(box.max_W.y())}));
    const double reach = std::max(margin, 0.0) + slack;
    const geometry::Vec2 pad(reach, reach);
    return grid_.query({box.min_W.head<2>() - pad, box.max_W.head<2>() + pad});
  }

 private:
  // Relative to the coordinates: far above the rounding of the bounds, far below any distance
  // the predicates tell apart.
  static constexpr double kRelativeSlack = 1e-9;
  geometry::SpatialGrid grid_;
};

// Whether o, moved along its push (`moved`), blocks a grasp candidate not in `blocked`
// (ascending): o has no loads (it is in no on fact), so no candidate's support exception applies.
bool blocks_another_grasp(const World& world, const CandidateGrid& grid, int o,
                          const SolidRef& moved, const std::vector<Candidate>& blocked) {
  const scene::PlanningParameters& planning = world.planning();
  // blocks_part looks no farther than the clearance (or, when it is ≤ 0, a negative tolerance).
  const double margin =
      std::max(planning.grasp_clearance, 0.0) + std::max(-planning.contact_tolerance, 0.0);
  for (const int b : grid.near(moved.bounds, margin)) {
    if (b == o) continue;
    for (int g = 0; g < candidates_of(world, b); ++g) {
      if (!candidate_of(world, b, g).graspable) continue;
      if (std::binary_search(blocked.begin(), blocked.end(), Candidate{b, g})) continue;
      if (blocks_gripper(moved, gripper_of(world, b, g), planning.grasp_clearance,
                         planning.contact_tolerance)) {
        return true;
      }
    }
  }
  return false;
}

// The candidates each object blocks, ascending.
std::vector<std::vector<Candidate>> blocked_candidates(
    const std::vector<GraspOption>& grasps, const std::vector<std::vector<GraspOption>>& more) {
  const int n = static_cast<int>(grasps.size());
  std::vector<std::vector<Candidate>> blocked(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b) {
    const int count = 1 + static_cast<int>(more[b].size());
    for (int g = 0; g < count; ++g) {
      const GraspOption& candidate = g == 0 ? grasps[b] : more[b][static_cast<std::size_t>(g - 1)];
      if (!candidate.graspable) continue;
      for (const int o : candidate.blockers) blocked[static_cast<std::size_t>(o)].emplace_back(b, g);
    }
  }
  for (std::vector<Candidate>& list : blocked) std::sort(list.begin(), list.end());
  return blocked;
}

// Whether a changed object may enter the answer at length j of the probe's push.
bool nearby_change(const AsideReuse& reuse, const PushProbe& probe, int j) {
  return std::any_of(reuse.changed_bodies.begin(), reuse.changed_bodies.end(),
                     [&](const Aabb& box) { return probe.sweep_may_reach(box, j); }) ||
         std::any_of(reuse.changed_grippers.begin(), reuse.changed_grippers.end(),
                     [&](const Aabb& box) { return probe.moved_may_reach(box, j); });
}

// The selection rule at a length j of o's push that frees a candidate o blocks (`mine`, the
// candidates o blocks, ascending): the push of that length is offered unless o there blocks a
// candidate it did not block before, or o's or the gripper's sweep meets an object.
std::optional<PushOption> offer_at(const World& world, const CandidateGrid& grid, int o,
                                   PushProbe& probe, int j, const std::vector<Candidate>& mine) {
  if (blocks_another_grasp(world, grid, o, probe.moved(j), mine) || probe.meets_anything(j)) {
    return std::nullopt;
  }
  return probe.push_at(j);
}

// What the previous search of one object along one direction found, in the previous indices.
class PreviousSearch {
 public:
  PreviousSearch() = default;
  PreviousSearch(const SymbolicState& previous, int old, int k)
      : previous_(&previous), old_(old), k_(k) {
    const std::vector<AsideScan>& scans = previous.aside_scans;
    first_ = std::lower_bound(scans.begin(), scans.end(), std::pair{old, k},
                              [](const AsideScan& a, const std::pair<int, int>& key) {
                                return std::pair{a.object, a.direction} < key;
                              });
    last_ = first_;
    while (last_ != scans.end() && last_->object == old && last_->direction == k) ++last_;
  }
  /// The least length freeing candidate g of the previous object `neighbour`, when scanned.
  std::optional<int> clear_at(int neighbour, int g) const {
    if (!previous_) return std::nullopt;
    const auto at = std::lower_bound(first_, last_, std::pair{neighbour, g},
                                     [](const AsideScan& a, const std::pair<int, int>& key) {
                                       return std::pair{a.neighbour, a.candidate} < key;
                                     });
    if (at == last_ || at->neighbour != neighbour || at->candidate != g) return std::nullopt;
    return at->clear_at;
  }
  /// The push's answer at length j, when it was tested: the push offered there, or nothing.
  std::optional<std::optional<PushOption>> answer_at(int j) const {
    if (!previous_) return std::nullopt;
    for (auto scan = first_; scan != last_; ++scan) {
      if (scan->clear_at != j) continue;
      const std::vector<AsidePush>& pushes = previous_->aside_pushes;
      const auto key = std::tuple{old_, k_, scan->neighbour, scan->candidate};
      const auto push = std::lower_bound(
          pushes.begin(), pushes.end(), key,
          [](const AsidePush& a, const std::tuple<int, int, int, int>& wanted) {
            return std::tuple{a.object, a.direction, a.neighbour, a.candidate} < wanted;
          });
      // A pull there means the push was not offered (pulls are tried only then).
      if (push != pushes.end() && !push->pull &&
          std::tuple{push->object, push->direction, push->neighbour, push->candidate} == key) {
        return std::optional<PushOption>(push->push);
      }
      return std::optional<PushOption>();
    }
    return std::nullopt;
  }

 private:
  const SymbolicState* previous_ = nullptr;
  int old_ = -1;
  int k_ = -1;
  std::vector<AsideScan>::const_iterator first_, last_;
};

// The push (or pull) of `probe` from candidate length j (the least that frees the neighbour's
// candidate), if it may be offered (memoised by j in `at_length`): o at its length blocks no
// grasp candidate outside `blocked`, and its sweep meets nothing. The length is j, or with
// ActionModel::farther_room_pushes the least from j on at which o blocks no such candidate.
// The test on o at its new place first: it needs no swept solid.
const std::optional<PushOption>& offer(const World& world, const CandidateGrid& grid, int o,
                                       PushProbe& probe, int j,
                                       const std::vector<Candidate>& blocked,
                                       std::map<int, std::optional<PushOption>>& at_length) {
  auto [it, inserted] = at_length.try_emplace(j);
  if (!inserted) return it->second;
  int end = j;
  if (world.actions.farther_room_pushes) {
    // On along the grid, past every candidate o would block on the way (o stays clear of the
    // neighbour's: each part's obstruction holds on one interval, which o has left).
    while (end < probe.size() && blocks_another_grasp(world, grid, o, probe.moved(end), blocked)) ++end;
    if (end >= probe.size()) return it->second;
  } else if (blocks_another_grasp(world, grid, o, probe.moved(end), blocked)) {
    return it->second;
  }
  if (!probe.meets_anything(end)) it->second = probe.push_at(end);
  return it->second;
}


/// A pull direction is towards the base when the cosine of its angle to it exceeds this.
constexpr double kTowardsCosine = 1e-9;

/// Per push direction of o, whether a pull along it is tried: the direction nearest to the robot
/// base (PullDirections::Nearest), every one with a component towards the base (Towards), or
/// every one (All); never one that would tip o into a pose no grasp fits
/// (pull_tips_into_ungraspable).
std::vector<char> pull_directions(const World& world, const ObjectModel& object, const Vec3& p_WB) {
  std::vector<char> pullable(object.push_directions_W.size(), 0);
  if (!world.actions.pulls) return pullable;
  if (world.actions.pull_directions == PullDirections::All) {
    std::fill(pullable.begin(), pullable.end(), 1);
  } else if (world.actions.pull_directions == PullDirections::Nearest) {
    const int k = towards_base(object, p_WB);
    if (k >= 0) pullable[static_cast<std::size_t>(k)] = 1;
  } else {
    const TowardsBase towards = towards_base_components(object, p_WB);
    for (std::size_t k = 0; k < pullable.size(); ++k) {
      // Towards the base by more than rounding: one at right angles to it (an object aligned
      // with the base) is not, whatever the compiler's floating-point contraction.
      pullable[k] = towards.along[k] > kTowardsCosine * towards.distance ? 1 : 0;
    }
  }
  for (std::size_t k = 0; k < pullable.size(); ++k) {
    if (pullable[k] && pull_tips_into_ungraspable(world, object, object.push_directions_W[k])) {
      pullable[k] = 0;  // it would leave o lying ungraspable
    }
  }
  return pullable;
}

}  // namespace

AsidePushes aside_pushes(const World& world, const AsideReuse* reuse,
                         UpdateStatistics* statistics) {
  const int n = static_cast<int>(world.objects.size());
  const std::vector<std::vector<Candidate>> blocked =
      blocked_candidates(world.grasps, world.more_grasps);
  const CandidateGrid grid(world);
  UpdateStatistics counts;

  const Vec3 p_WB = world.scene->robot.X_WB.translation();
  AsidePushes out;
  for (int o = 0; o < n; ++o) {
    const std::vector<Candidate>& mine = blocked[static_cast<std::size_t>(o)];
    if (mine.empty() || !world.supports[o].empty() || !world.loads[o].empty()) continue;
    const int old = reuse && reuse->same_partners[static_cast<std::size_t>(o)]
                        ? reuse->old_of[static_cast<std::size_t>(o)]
                        : -1;
    const int directions = static_cast<int>(world.objects[o].push_directions_W.size());
    const ObjectModel& object = world.objects[o];
    const std::vector<char> pullable = pull_directions(world, object, p_WB);
    for (int k = 0; k < directions; ++k) {
      PushProbe probe(world, o, k);
      if (probe.size() == 0) continue;
      const PreviousSearch before =
          old >= 0 ? PreviousSearch(*reuse->previous, old, k) : PreviousSearch();
      // The least length freeing each candidate, and the answer at each such length (shared:
      // several candidates of a neighbour are often freed at the same length).
      std::map<int, std::optional<PushOption>> at_length, pulled_at_length;
      std::optional<PushProbe> pull;  // the same grid: o moves the same way
      for (const auto& [neighbour, g] : mine) {
        std::optional<int> clear_at;
        const int old_neighbour = old >= 0 ? reuse->old_of[static_cast<std::size_t>(neighbour)] : -1;
        if (old_neighbour >= 0) clear_at = before.clear_at(old_neighbour, g);
        if (clear_at) {
          ++counts.aside_kept;
        } else {
          const int found = probe.first_clear_of(gripper_of(world, neighbour, g));
          clear_at = found < probe.size() ? found : -1;
          ++counts.aside_searched;
        }
        const int j = *clear_at;
        out.scans.push_back({o, k, neighbour, g, j});
        if (j < 0) continue;
        auto [it, inserted] = at_length.try_emplace(j);
        if (inserted) {
          // Answers are kept only under the plain rule (farther pushes look past length j).
          std::optional<std::optional<PushOption>> kept;
          if (old >= 0 && !world.actions.farther_room_pushes && !nearby_change(*reuse, probe, j)) {
            kept = before.answer_at(j);
          }
          if (kept) {
            it->second = std::move(*kept);
            ++counts.aside_lengths_kept;
          } else {
            at_length.erase(it);  // offer() memoises into at_length itself
            const std::optional<PushOption> offered =
                world.actions.farther_room_pushes ? offer(world, grid, o, probe, j, mine, at_length)
                                                  : offer_at(world, grid, o, probe, j, mine);
            it = at_length.insert_or_assign(j, offered).first;
            ++counts.aside_lengths_tested;
          }
        }
        if (it->second) {
          out.pushes.push_back({o, k, neighbour, g, *it->second, false});
          continue;
        }
        // A pull where no push of o along k frees the candidate (computed afresh each time).
        if (!pullable[static_cast<std::size_t>(k)]) continue;
        if (!pull) pull.emplace(world, o, k, true);
        const std::optional<PushOption>& pulled =
            offer(world, grid, o, *pull, j, mine, pulled_at_length);
        if (pulled) out.pushes.push_back({o, k, neighbour, g, *pulled, true});
      }
    }
  }
  if (statistics) {
    statistics->aside_searched = counts.aside_searched;
    statistics->aside_kept = counts.aside_kept;
    statistics->aside_lengths_tested = counts.aside_lengths_tested;
    statistics->aside_lengths_kept = counts.aside_lengths_kept;
  }
  return out;
}

}  // namespace tabula::predicates::internal
