#include "tabula/predicates/room_push.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

namespace tabula::predicates::internal {
namespace {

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

// The selection rule: the pushes aside of o along its direction k, appended to out (ascending
// by neighbour and candidate). `mine` holds the candidates o blocks, ascending. Returns the
// last candidate length tested against the other objects (−1 if none).
int offer_aside(const World& world, const CandidateGrid& grid, int o, int k, PushProbe& probe,
                const std::vector<Candidate>& mine, std::vector<AsidePush>& out) {
  // Whether the push of candidate length j may be offered, and its option, by j: several
  // candidates of a neighbour are often freed at the same length. The test on o at its new
  // place first: it needs no swept solid.
  std::map<int, std::optional<PushOption>> at_length;
  for (const auto& [neighbour, g] : mine) {
    const int j = probe.first_clear_of(gripper_of(world, neighbour, g));
    if (j >= probe.size()) continue;
    auto [it, inserted] = at_length.try_emplace(j);
    if (inserted && !blocks_another_grasp(world, grid, o, probe.moved(j), mine) &&
        !probe.meets_anything(j)) {
      it->second = probe.push_at(j);
    }
    if (it->second) out.push_back({o, k, neighbour, g, *it->second});
  }
  return at_length.empty() ? -1 : at_length.rbegin()->first;
}

// Whether the pushes aside of o (kept from the previous state) can be taken from it: o blocks
// the same candidates, all of kept objects (so with the same grippers), as it did.
bool blocks_as_before(const AsideReuse& reuse, const std::vector<Candidate>& before,
                      const std::vector<Candidate>& now) {
  if (before.size() != now.size()) return false;
  for (std::size_t i = 0; i < now.size(); ++i) {
    const int neighbour = reuse.kept_as[static_cast<std::size_t>(before[i].first)];
    if (neighbour < 0 || Candidate{neighbour, before[i].second} != now[i]) return false;
  }
  return true;
}

}  // namespace

AsidePushes aside_pushes(const World& world, const AsideReuse* reuse, int* searched, int* kept) {
  const int n = static_cast<int>(world.objects.size());
  const std::vector<std::vector<Candidate>> blocked =
      blocked_candidates(world.grasps, world.more_grasps);
  std::vector<std::vector<Candidate>> blocked_before;
  if (reuse) {
    blocked_before = blocked_candidates(reuse->previous->grasps, reuse->previous->more_grasps);
  }
  const CandidateGrid grid(world);
  int count = 0, taken = 0;

  AsidePushes out;
  out.tested_up_to.reserve(static_cast<std::size_t>(n));
  for (int o = 0; o < n; ++o) {
    const int directions = static_cast<int>(world.objects[o].push_directions_W.size());
    PerDirection<int>& tested = out.tested_up_to.emplace_back(directions);
    std::fill(tested.begin(), tested.end(), -1);
    const std::vector<Candidate>& mine = blocked[static_cast<std::size_t>(o)];
    if (mine.empty() || !world.supports[o].empty() || !world.loads[o].empty()) continue;
    // The previous pushes aside of o, when they may be kept (its previous eligibility follows:
    // the same partners, none, and the same candidates blocked).
    const int old = reuse ? reuse->old_of[static_cast<std::size_t>(o)] : -1;
    const bool may_keep =
        old >= 0 && blocks_as_before(*reuse, blocked_before[static_cast<std::size_t>(old)], mine);
    for (int k = 0; k < directions; ++k) {
      PushProbe probe(world, o, k);
      if (probe.size() == 0) continue;
      if (may_keep) {
        const int up_to = reuse->previous->aside_tested_up_to[static_cast<std::size_t>(old)][k];
        if (std::none_of(reuse->changed.begin(), reuse->changed.end(),
                         [&](const Aabb& box) { return probe.may_consult(box, up_to); })) {
          tested[k] = up_to;
          const std::vector<AsidePush>& previous = reuse->previous->aside_pushes;
          auto first = std::lower_bound(previous.begin(), previous.end(), std::pair{old, k},
                                        [](const AsidePush& a, const std::pair<int, int>& key) {
                                          return std::pair{a.object, a.direction} < key;
                                        });
          for (; first != previous.end() && first->object == old && first->direction == k;
               ++first) {
            AsidePush push = *first;
            push.object = o;
            push.neighbour = reuse->kept_as[static_cast<std::size_t>(push.neighbour)];
            out.pushes.push_back(std::move(push));
            ++taken;
          }
          continue;
        }
      }
      tested[k] = offer_aside(world, grid, o, k, probe, mine, out.pushes);
      ++count;
    }
  }
  if (searched) *searched = count;
  if (kept) *kept = taken;
  return out;
}

}  // namespace tabula::predicates::internal
