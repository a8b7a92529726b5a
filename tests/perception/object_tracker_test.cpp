// Stable ids across the observations of the loop on perceived objects (perception/
// object_tracker.hpp): association by footprint overlap, change detection with a tolerance,
// removal only by a grasp.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tabula/perception/object_tracker.hpp"
#include "tabula/scene/scene.hpp"

namespace tabula::perception {
namespace {

using geometry::Vec3;

constexpr double kTop = 0.74;
constexpr double kCube = 0.06;

/// A perceived object: a cube at (x, y) on the table, with perception's throwaway id.
scene::SceneObject cube(const std::string& id, double x, double y) {
  scene::SceneObject o;
  o.id = id;
  o.shape.kind = scene::ShapeKind::Box;
  o.shape.size = Vec3(kCube, kCube, kCube);
  o.X_WO = geometry::pose_from_xyz_rpy(Vec3(x, y, kTop + kCube / 2), Vec3::Zero());
  return o;
}

std::vector<std::string> ids(const std::vector<scene::SceneObject>& objects) {
  std::vector<std::string> out;
  for (const scene::SceneObject& o : objects) out.push_back(o.id);
  return out;
}

TEST(ObjectTracker, FirstObservationNumbersTheObjects) {
  ObjectTracker tracker;
  const auto out = tracker.update({cube("obj7", 0.5, 0.0), cube("obj3", 0.7, 0.0)});
  EXPECT_EQ(ids(out), (std::vector<std::string>{"obj0", "obj1"}));
}

TEST(ObjectTracker, AnObjectMovedByOneCentimetreKeepsItsIdAndIsReportedMoved) {
  ObjectTracker tracker;
  (void)tracker.update({cube("obj0", 0.5, 0.0), cube("obj1", 0.7, 0.0)});
  // Segment order swapped, the first object moved 1 cm along y.
  const auto out = tracker.update({cube("obj0", 0.7, 0.0), cube("obj1", 0.5, 0.01)});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(ids(out), (std::vector<std::string>{"obj0", "obj1"}));
  EXPECT_NEAR(out[0].X_WO.translation().y(), 0.01, 1e-12);  // beyond the tolerance: the new pose
  EXPECT_NEAR(out[1].X_WO.translation().x(), 0.7, 1e-12);
}

TEST(ObjectTracker, JitterWithinTheToleranceReportsTheObjectExactlyAsBefore) {
  ObjectTracker tracker;
  const auto first = tracker.update({cube("obj0", 0.5, 0.0)});
  const double jitter = kUnchangedShift_m / 2;
  const auto out = tracker.update({cube("obj0", 0.5 + jitter, -jitter / 2)});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, "obj0");
  EXPECT_TRUE(out[0].X_WO.isApprox(first[0].X_WO, 0.0)) << "the model kept bit for bit";
}

TEST(ObjectTracker, AGraspedObjectIsGoneAndNotReportedAgain) {
  ObjectTracker tracker;
  (void)tracker.update({cube("obj0", 0.5, 0.0), cube("obj1", 0.7, 0.0)});
  tracker.removed("obj0");
  const auto out = tracker.update({cube("obj0", 0.7, 0.0)});
  EXPECT_EQ(ids(out), (std::vector<std::string>{"obj1"}));
  // Seen again where the grasp took it (it was put back, or a new one): a new object.
  const auto again = tracker.update({cube("obj0", 0.5, 0.0), cube("obj1", 0.7, 0.0)});
  EXPECT_EQ(ids(again), (std::vector<std::string>{"obj1", "obj2"}));
}

TEST(ObjectTracker, AnUnseenObjectIsKeptForAWhileNotRemoved) {
  ObjectTracker tracker;
  (void)tracker.update({cube("obj0", 0.5, 0.0), cube("obj1", 0.7, 0.0)});
  for (int k = 1; k <= kMaxUnseenObservations; ++k) {
    const auto out = tracker.update({cube("obj0", 0.5, 0.0)});
    EXPECT_EQ(ids(out), (std::vector<std::string>{"obj0", "obj1"})) << "observation " << k;
  }
  EXPECT_EQ(ids(tracker.update({cube("obj0", 0.5, 0.0)})), (std::vector<std::string>{"obj0"}));
}

TEST(ObjectTracker, APushedObjectIsFoundWhereThePushSentIt) {
  ObjectTracker tracker;
  (void)tracker.update({cube("obj0", 0.5, 0.0), cube("obj1", 0.7, 0.0)});
  tracker.pushed("obj0", Vec3(0, 0.1, 0));  // 10 cm: no overlap with where it was
  const auto out = tracker.update({cube("p0", 0.7, 0.0), cube("p1", 0.5, 0.1)});
  EXPECT_EQ(ids(out), (std::vector<std::string>{"obj0", "obj1"}));
  EXPECT_NEAR(out[0].X_WO.translation().y(), 0.1, 1e-12);
}

TEST(ObjectTracker, NeighboursApartAreNotConfused) {
  ObjectTracker tracker;
  (void)tracker.update({cube("obj0", 0.5, 0.0)});
  // Another object 4 cm away (footprints overlapping by a third: IoU 0.2 < kMinAssociationIoU),
  // the first one gone.
  const auto out = tracker.update({cube("obj0", 0.5 + 0.04, 0.0)});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, "obj1");
}

TEST(ObjectTracker, WithoutKeptModelsEveryObjectIsAsPerceivedNow) {
  ObjectTracker tracker;
  (void)tracker.update({cube("obj0", 0.5, 0.0), cube("obj1", 0.7, 0.0)});
  const auto out = tracker.update({cube("x", 0.501, 0.0)}, /*keep_models=*/false);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, "obj0");
  EXPECT_NEAR(out[0].X_WO.translation().x(), 0.501, 1e-12);
}

}  // namespace
}  // namespace tabula::perception
