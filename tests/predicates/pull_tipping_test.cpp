// A pull drags an object from its top (ActionModel::pull_height_ratio): a tall one tips over its
// leading bottom edge instead of sliding; a pull that would leave it lying wider than any grasp
// fits is not offered (push.cpp, pull_tips_into_ungraspable). The cluster is dense_scenes.hpp's
// (seed 123's table), where MuJoCo's pull of box7 (6.7 × 11.4 cm, 14.8 cm high) laid it on its
// side, 11.4 cm wide.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>
#include <string>

#include "predicates/dense_scenes.hpp"
#include "tabula/predicates/predicates.hpp"

namespace tabula::predicates {
namespace {

using testing::seed123_cluster;

// Pulls of each object (aside and until graspable) offered in `state`, by object id.
std::string pulled_objects(const SymbolicState& state) {
  std::vector<bool> pulled(state.objects.size(), false);
  for (const AsidePush& aside : state.aside_pushes) {
    if (aside.pull) pulled[static_cast<std::size_t>(aside.object)] = true;
  }
  for (std::size_t o = 0; o < state.objects.size(); ++o) {
    for (const PushOption& push : state.pushes[o]) {
      if (push.offered && push.pull) pulled[o] = true;
    }
  }
  std::string ids;
  for (std::size_t o = 0; o < state.objects.size(); ++o) {
    if (pulled[o]) ids += (ids.empty() ? "" : " ") + state.objects[o].id;
  }
  return ids;
}

ActionModel nearest_pulls() {
  ActionModel model = ActionModel::extended();
  model.pull_directions = PullDirections::Nearest;
  return model;
}

ActionModel sliding(ActionModel model) {
  model.pull_height_ratio = std::numeric_limits<double>::infinity();  // pulls always slide
  return model;
}

// The directions of box7's pulls that make room in `state`.
std::set<int> box7_pull_directions(const SymbolicState& state) {
  std::set<int> directions;
  for (const AsidePush& aside : state.aside_pushes) {
    if (aside.pull && state.objects[aside.object].id == "box7") directions.insert(aside.direction);
  }
  return directions;
}

// Pulls along the direction nearest to the base only: box7's would tip it, so none is offered.
TEST(PullTipping, ATallBoxIsNotPulledWhereItWouldLieUngraspable) {
  const scene::Scene scene = seed123_cluster();
  EXPECT_EQ(pulled_objects(compute_predicates(scene, sliding(nearest_pulls()))), "box7");
  EXPECT_EQ(pulled_objects(compute_predicates(scene, nearest_pulls())), "");
}

// Pulls along every direction towards the base (the default): box7 is pulled only along
// directions where it slides or lies graspable, never along the nearest one.
TEST(PullTipping, AlongTheDirectionsTowardsTheBaseOnlyThoseThatLeaveItGraspable) {
  const scene::Scene scene = seed123_cluster();
  const auto directions = [&](const ActionModel& model) {
    return box7_pull_directions(compute_predicates(scene, model));
  };
  const std::set<int> nearest = directions(sliding(nearest_pulls()));
  ASSERT_EQ(nearest.size(), 1u);
  const std::set<int> all = directions(sliding(ActionModel::extended()));
  const std::set<int> kept = directions(ActionModel::extended());
  EXPECT_TRUE(all.count(*nearest.begin()));
  EXPECT_FALSE(kept.count(*nearest.begin()));
  EXPECT_FALSE(kept.empty());
  EXPECT_TRUE(std::includes(all.begin(), all.end(), kept.begin(), kept.end()));
  EXPECT_LT(kept.size(), all.size());
}

TEST(PullTipping, ATallBoxThatWouldLieGraspableIsPulled) {
  // 6.7 × 8.0 cm (box7's footprint narrowed), 14.8 cm high: it tips, and lies 8 cm wide, which
  // the 9 cm a grasp fits takes.
  const std::string pulled =
      pulled_objects(compute_predicates(seed123_cluster(0.08), ActionModel::extended()));
  EXPECT_NE(pulled.find("box7"), std::string::npos) << pulled;
}

TEST(PullTipping, ThePapersModelHasNoPulls) {
  EXPECT_EQ(pulled_objects(compute_predicates(seed123_cluster(), ActionModel::paper())), "");
}

}  // namespace
}  // namespace tabula::predicates
