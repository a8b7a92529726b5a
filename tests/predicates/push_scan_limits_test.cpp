// Unit tests of the push scan's checked arithmetic (issue 11 item 4): a huge table with a huge
// max_push (parameters set directly, no scene-file ranges) is a clear error, never a crash or a
// giant allocation; a long scan within the limit works; extreme cost gains stay in range.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "predicates/scene_builders.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/predicates/push.hpp"

namespace {

using namespace tabula;
using predicates::testing::add_box;
using predicates::testing::empty_table;

// One box, alone, in the middle of a square table of this side (metres).
scene::Scene lone_box_on_table(double side) {
  scene::Scene scene = empty_table();
  scene.table.size = {side, side};
  add_box(scene, "lone", {0.05, 0.05, 0.06}, 0.8, 0.0);
  return scene;
}

TEST(PushScanLimits, HugeTableAndMaxPushIsAnErrorNamingTheFieldAndLimit) {
  // The case: an int overflow of the step count used to leave the scan empty (139).
  scene::Scene scene = lone_box_on_table(2e12);
  scene.planning.max_push = 1e12;
  try {
    predicates::compute_predicates(scene);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("planning.max_push"), std::string::npos) << what;
    EXPECT_NE(what.find("\"lone\" dir1"), std::string::npos) << what;
    EXPECT_NE(what.find("1e+12 m"), std::string::npos) << what;  // readable numbers
    EXPECT_NE(what.find("1.04858e+06 supported"), std::string::npos) << what;
  }
}

TEST(PushScanLimits, JustBeyondTheLimitIsAnErrorJustWithinIsNot) {
  const double step = predicates::kPushScanStep;
  const double limit_length = (predicates::kMaxPushScanCandidates - 2) * step;
  scene::Scene scene = lone_box_on_table(1e5);  // edges 5e4 m away: max_push decides
  scene.planning.max_push = scene.planning.min_push + limit_length + 10 * step;
  EXPECT_THROW(predicates::compute_predicates(scene), std::invalid_argument);
  scene.planning.max_push = scene.planning.min_push + limit_length - 10 * step;
  const predicates::SymbolicState state = predicates::compute_predicates(scene);
  ASSERT_EQ(state.pushes.size(), 1u);
  for (const predicates::PushOption& push : state.pushes[0]) {
    EXPECT_TRUE(push.offered) << push.reason;
    EXPECT_DOUBLE_EQ(push.length, scene.planning.min_push);  // graspable right away
  }
}

TEST(PushScanLimits, InfiniteMaxPushOnAFiniteTableScansToTheEdge) {
  scene::Scene scene = lone_box_on_table(100);
  scene.planning.max_push = std::numeric_limits<double>::infinity();
  const predicates::SymbolicState state = predicates::compute_predicates(scene);
  for (const predicates::PushOption& push : state.pushes[0]) EXPECT_TRUE(push.offered);
}

TEST(PushScanLimits, NonFiniteScanIsAnErrorNotACrash) {
  scene::Scene scene = lone_box_on_table(1.0);
  scene.table.size = {std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity()};
  scene.planning.max_push = std::numeric_limits<double>::infinity();
  EXPECT_THROW(predicates::compute_predicates(scene), std::invalid_argument);
  scene.planning.max_push = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(predicates::compute_predicates(scene), std::invalid_argument);
}

TEST(PushScanLimits, ExtremeCostGainsStayInRange) {
  scene::PlanningParameters planning;
  planning.cost_gain = 1e308;
  EXPECT_EQ(predicates::push_cost(0.0, planning), predicates::kMaxPushCost);
  planning.cost_gain = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(predicates::push_cost(0.0, planning), predicates::kMaxPushCost);
  planning.cost_gain = -1e308;  // e^(−∞) = 0: the ceiling stays 0, as before
  EXPECT_EQ(predicates::push_cost(0.0, planning), predicates::Cost{0});
  EXPECT_EQ(predicates::push_cost(planning.safe_distance, planning), predicates::Cost{1});
}

}  // namespace
