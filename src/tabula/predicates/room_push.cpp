#include "tabula/predicates/room_push.hpp"

#include <algorithm>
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

  std::vector<AsidePush> out;
  for (int o = 0; o < n; ++o) {
    const std::vector<Candidate>& mine = blocked[static_cast<std::size_t>(o)];
    if (mine.empty() || !world.supports[o].empty() || !world.loads[o].empty()) continue;
    const int directions = static_cast<int>(world.objects[o].push_directions_W.size());
    for (int k = 0; k < directions; ++k) {
      PushProbe probe(world, o, k);
      if (probe.size() == 0) continue;
      // Whether the push of candidate length j may be offered, and its option, by j: several
      // candidates of a neighbour are often freed at the same length. The test on o at its
      // new place first: it needs no swept solid.
      std::map<int, std::optional<PushOption>> at_length;
      for (const auto& [neighbour, g] : mine) {
        const int j = probe.first_clear_of(gripper_of(world, neighbour, g));
        if (j >= probe.size()) continue;
        auto [it, inserted] = at_length.try_emplace(j);
        if (inserted && !blocks_another_grasp(world, o, probe.moved(j), mine) &&
            !probe.meets_anything(j)) {
          it->second = probe.push_at(j);
        }
        if (it->second) out.push_back({o, k, neighbour, g, *it->second});
      }
    }
  }
  return out;
}

}  // namespace tabula::predicates::internal
