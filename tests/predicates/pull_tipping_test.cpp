// A pull drags an object from its top (ActionModel::pull_height_ratio): a tall one tips over its
// leading bottom edge instead of sliding; a pull that would leave it lying wider than any grasp
// fits is not offered (push.cpp, pull_tips_into_ungraspable). The cluster is dense_scenes.hpp's
// (seed 123's table), where MuJoCo's pull of box7 (6.7 × 11.4 cm, 14.8 cm high) laid it on its
// side, 11.4 cm wide.
#include <gtest/gtest.h>

#include <limits>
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

TEST(PullTipping, ATallBoxIsNotPulledWhereItWouldLieUngraspable) {
  ActionModel sliding = ActionModel::extended();
  sliding.pull_height_ratio = std::numeric_limits<double>::infinity();  // pulls always slide
  const scene::Scene scene = seed123_cluster();
  EXPECT_EQ(pulled_objects(compute_predicates(scene, sliding)), "box7");
  EXPECT_EQ(pulled_objects(compute_predicates(scene, ActionModel::extended())), "");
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
