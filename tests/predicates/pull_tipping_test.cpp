// A pull drags an object from its top (ActionModel::pull_height_ratio): a tall one tips over its
// leading bottom edge instead of sliding; a pull that would leave it lying wider than any grasp
// fits is not offered (push.cpp, pull_tips_into_ungraspable). The cluster is dense_rows_test's
// (seed 123's table), where MuJoCo's pull of box7 (6.7 × 11.4 cm, 14.8 cm high) laid it on its
// side, 11.4 cm wide.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "predicates/scene_builders.hpp"
#include "tabula/predicates/predicates.hpp"

namespace tabula::predicates {
namespace {

scene::Scene cluster() {
  scene::Scene scene = testing::with_wam(testing::empty_table());
  testing::add_cylinder(scene, "cyl3", 0.0206054, 0.0874891, 0.5164022, -0.0556314, 0.7252435);
  testing::add_box(scene, "box4", {0.0505360, 0.1109242, 0.1116695}, 0.6039691, -0.0678317,
                   0.7256510);
  testing::add_box(scene, "box5", {0.0674201, 0.0798053, 0.1470344}, 0.5979957, -0.1628255,
                   2.5325186);
  testing::add_box(scene, "box7", {0.0666096, 0.1137242, 0.1475563}, 0.5034317, -0.1642623,
                   2.8357626);
  return scene;
}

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
  const scene::Scene scene = cluster();
  EXPECT_EQ(pulled_objects(compute_predicates(scene, sliding)), "box7");
  EXPECT_EQ(pulled_objects(compute_predicates(scene, ActionModel::extended())), "");
}

TEST(PullTipping, ATallBoxThatWouldLieGraspableIsPulled) {
  // 6.7 × 8.0 cm (box7's footprint narrowed), 14.8 cm high: it tips, and lies 8 cm wide, which
  // the 9 cm a grasp fits takes.
  scene::Scene scene = cluster();
  scene.objects.pop_back();
  testing::add_box(scene, "box7", {0.0666096, 0.08, 0.1475563}, 0.5034317, -0.1642623,
                   2.8357626);
  const std::string pulled = pulled_objects(compute_predicates(scene, ActionModel::extended()));
  EXPECT_NE(pulled.find("box7"), std::string::npos) << pulled;
}

TEST(PullTipping, ThePapersModelHasNoPulls) {
  EXPECT_EQ(pulled_objects(compute_predicates(cluster(), ActionModel::paper())), "");
}

}  // namespace
}  // namespace tabula::predicates
