#include "tabula/predicates/room_push.hpp"

#include <algorithm>
#include <map>
#include <optional>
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

// Whether o, moved along its push (`moved`), blocks a grasp candidate not in `blocked`
// (ascending): o has no loads (it is in no on fact), so no candidate's support exception applies.
bool blocks_another_grasp(const World& world, int o, const SolidRef& moved,
                          const std::vector<Candidate>& blocked) {
  const scene::PlanningParameters& planning = world.planning();
  const int n = static_cast<int>(world.objects.size());
  for (int b = 0; b < n; ++b) {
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

// The push (or pull) of `probe` from candidate length j (the least that frees the neighbour's
// candidate), if it may be offered (memoised by j in `at_length`): o at its length blocks no
// grasp candidate outside `blocked`, and its sweep meets nothing. The length is j, or with
// ActionModel::farther_room_pushes the least from j on at which o blocks no such candidate.
// The test on o at its new place first: it needs no swept solid.
const std::optional<PushOption>& offer(const World& world, int o, PushProbe& probe, int j,
                                       const std::vector<Candidate>& blocked,
                                       std::map<int, std::optional<PushOption>>& at_length) {
  auto [it, inserted] = at_length.try_emplace(j);
  if (!inserted) return it->second;
  int end = j;
  if (world.actions.farther_room_pushes) {
    // On along the grid, past every candidate o would block on the way (o stays clear of the
    // neighbour's: each part's obstruction holds on one interval, which o has left).
    while (end < probe.size() && blocks_another_grasp(world, o, probe.moved(end), blocked)) ++end;
    if (end >= probe.size()) return it->second;
  } else if (blocks_another_grasp(world, o, probe.moved(end), blocked)) {
    return it->second;
  }
  if (!probe.meets_anything(end)) it->second = probe.push_at(end);
  return it->second;
}

// The index of o's push direction that points most towards the robot base at p_WB (the first
// of equals), or −1 when none has a positive component towards it.
int towards_base(const ObjectModel& object, const Vec3& p_WB) {
  const Vec2 c = footprint_centroid(object.footprint);
  const Vec2 to_base(p_WB.x() - c.x(), p_WB.y() - c.y());
  int best = -1;
  double best_dot = 0;
  for (int k = 0; k < static_cast<int>(object.push_directions_W.size()); ++k) {
    const Vec3& d = object.push_directions_W[k];
    const double dot = d.x() * to_base.x() + d.y() * to_base.y();
    if (dot > best_dot) {
      best = k;
      best_dot = dot;
    }
  }
  return best;
}

}  // namespace

std::vector<AsidePush> aside_pushes(const World& world) {
  const int n = static_cast<int>(world.objects.size());
  // The candidates each object blocks, ascending.
  std::vector<std::vector<Candidate>> blocked(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b) {
    for (int g = 0; g < candidates_of(world, b); ++g) {
      const GraspOption& candidate = candidate_of(world, b, g);
      if (!candidate.graspable) continue;
      for (const int o : candidate.blockers) blocked[static_cast<std::size_t>(o)].emplace_back(b, g);
    }
  }
  for (std::vector<Candidate>& list : blocked) std::sort(list.begin(), list.end());

  const Vec3 p_WB = world.scene->robot.X_WB.translation();
  std::vector<AsidePush> out;
  for (int o = 0; o < n; ++o) {
    const std::vector<Candidate>& mine = blocked[static_cast<std::size_t>(o)];
    if (mine.empty() || !world.supports[o].empty() || !world.loads[o].empty()) continue;
    const int directions = static_cast<int>(world.objects[o].push_directions_W.size());
    const int pull_direction = world.actions.pulls ? towards_base(world.objects[o], p_WB) : -1;
    for (int k = 0; k < directions; ++k) {
      PushProbe probe(world, o, k);
      if (probe.size() == 0) continue;
      // Whether the push of candidate length j may be offered, and its option, by j: several
      // candidates of a neighbour are often freed at the same length. The test on o at its
      // new place first: it needs no swept solid.
      std::map<int, std::optional<PushOption>> at_length, pulled_at_length;
      std::optional<PushProbe> pull;  // the same grid: o moves the same way
      for (const auto& [neighbour, g] : mine) {
        const int j = probe.first_clear_of(gripper_of(world, neighbour, g));
        if (j >= probe.size()) continue;
        const std::optional<PushOption>& pushed =
            offer(world, o, probe, j, mine, at_length);
        if (pushed) {
          out.push_back({o, k, neighbour, g, *pushed, false});
          continue;
        }
        if (k != pull_direction) continue;
        if (!pull) pull.emplace(world, o, k, true);
        const std::optional<PushOption>& pulled =
            offer(world, o, *pull, j, mine, pulled_at_length);
        if (pulled) {
          out.push_back({o, k, neighbour, g, *pulled, true});
        }
      }
    }
  }
  return out;
}

}  // namespace tabula::predicates::internal
