// Boxes standing exactly on the table stay there when the MuJoCo world is built: MuJoCo 2.2's
// box–box collider returned phantom contacts a whole table thick for them (seeds 144 and 192 of
// `tabula generate --objects 10` lost a box before any action); the world drops those. An
// object that does fall off while the executor's world comes to rest is not observed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tabula/scene/scene.hpp"
#include "tabula/sim/mujoco/mujoco_executor.hpp"
#include "tabula/sim/mujoco/settle.hpp"

namespace tabula::sim {
namespace {

using geometry::Vec3;

constexpr double kTableTop = 0.74;
/// Boxes at rest settle by a fraction of a millimetre into the table (MuJoCo's soft contacts).
constexpr double kStill = 0.001;

/// `tabula generate --objects 10 --seed 144`'s table (0.9 × 1.0 centred at (0.8, 0)) with the
/// boxes that were kicked: box3 (moved 120 mm, turned 180°) and box6 (fell off), each alone
/// (either was kicked without the other) and both, at their generated sizes and poses.
scene::SceneObject box(const std::string& id, const Vec3& size, double x, double y,
                       double yaw) {
  scene::SceneObject o;
  o.id = id;
  o.shape.kind = scene::ShapeKind::Box;
  o.shape.size = size;
  o.X_WO = geometry::pose_from_xyz_rpy(Vec3(x, y, kTableTop + size.z() / 2), Vec3(0, 0, yaw));
  return o;
}
scene::SceneObject box3() {
  return box("box3", Vec3(0.056055454170117085, 0.0823017130623752, 0.10040603266380795),
             0.6226486602655938, -0.17619105496575438, -2.2959088915464028);
}
scene::SceneObject box6() {
  return box("box6", Vec3(0.07988638973784144, 0.11325597310312882, 0.04709076444635678),
             0.4360930041298959, -0.11547590635777547, -1.400366379558593);
}
scene::Scene seed144_with(std::vector<scene::SceneObject> objects) {
  scene::Scene s;
  s.table.X_WT = geometry::pose_from_xyz_rpy(Vec3(0.8, 0, kTableTop), Vec3::Zero());
  s.table.size = geometry::Vec2(0.9, 1.0);
  s.objects = std::move(objects);
  return s;
}

double turn(const geometry::Pose& a, const geometry::Pose& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

TEST(MujocoPhantomContacts, BoxesStandingOnTheTableStayWhereTheyAreWhenSettled) {
  for (const scene::Scene& s : {seed144_with({box3()}), seed144_with({box6()}),
                                seed144_with({box3(), box6()})}) {
    const SettleResult r = settle_scene(s);
    EXPECT_TRUE(r.at_rest);
    EXPECT_EQ(r.lost, 0);
    EXPECT_EQ(r.moved, 0);
    ASSERT_EQ(r.scene.objects.size(), s.objects.size());
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
      const geometry::Pose& X = r.scene.objects[i].X_WO;
      EXPECT_LT((X.translation() - s.objects[i].X_WO.translation()).norm(), kStill)
          << s.objects[i].id << " at " << X.translation().transpose();
      EXPECT_LT(turn(X, s.objects[i].X_WO), 1e-3) << s.objects[i].id;
    }
  }
}

TEST(MujocoPhantomContacts, TheExecutorsWorldKeepsThemToo) {
  MujocoExecutor executor(seed144_with({box3(), box6()}));
  EXPECT_TRUE(executor.fell_off().empty());
  const scene::Scene world = executor.observe();
  ASSERT_EQ(world.objects.size(), 2u);
  EXPECT_LT((world.objects[1].X_WO.translation() - box6().X_WO.translation()).norm(), kStill);
}

TEST(MujocoPhantomContacts, AnObjectThatFallsOffWhileTheWorldIsBuiltIsNotObserved) {
  // "over" stands with its centre 2 cm beyond the table's −y edge (y = −0.5): it tips off.
  scene::Scene s = seed144_with({box3()});
  s.objects.push_back(box("over", Vec3(0.05, 0.05, 0.05), 0.8, -0.52, 0));
  MujocoExecutor executor(s);
  ASSERT_EQ(executor.fell_off().size(), 1u);
  EXPECT_EQ(executor.fell_off()[0], "over");
  const scene::Scene world = executor.observe();
  ASSERT_EQ(world.objects.size(), 1u);
  EXPECT_EQ(world.objects[0].id, "box3");
}

}  // namespace
}  // namespace tabula::sim
