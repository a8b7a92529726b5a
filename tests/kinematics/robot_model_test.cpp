// RobotModel: the bundled URDFs against their DH tables (built directly as KDL frames), the
// Jacobian against finite differences, the model's facts, and the errors for broken URDFs.
#include "tabula/kinematics/robot_model.hpp"
#include "tabula/kinematics/robot_model_impl.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace tabula::kinematics {
namespace {

using geometry::Pose;
using geometry::Vec3;

constexpr double kPi = std::numbers::pi;
constexpr double kExact = 1e-12;      // same kinematics, different evaluation order
constexpr double kFiniteStep = 1e-6;  // rad, central differences
constexpr double kJacobianTolerance = 1e-6;
constexpr int kRandomConfigurations = 200;
const std::string kRobotsDirectory = std::string(TABULA_TEST_DATA_DIR) + "/../../data/robots";

struct DhRow {
  double a, alpha, d;
};

// shared/original-implementation.md, standard DH, here as (a, alpha, d) per joint.
const std::vector<DhRow> kWamDh = {
    {0, -kPi / 2, 0},     {0, kPi / 2, 0},    {0.045, -kPi / 2, 0.55},
    {-0.045, kPi / 2, 0}, {0, -kPi / 2, 0.3}, {0, kPi / 2, 0},
    {0, 0, 0.06}};
constexpr double kWamToolOffset = 0.115;

// Franka's published modified (Craig) DH as (a, alpha, d) per joint, then the flange.
const std::vector<DhRow> kPandaDh = {
    {0, 0, 0.333},        {0, -kPi / 2, 0},           {0, kPi / 2, 0.316},
    {0.0825, kPi / 2, 0}, {-0.0825, -kPi / 2, 0.384}, {0, kPi / 2, 0},
    {0.088, kPi / 2, 0}};
const DhRow kPandaFlange = {0, 0, 0.107};
constexpr double kPandaTcpOffset = 0.1034;

KDL::Frame wam_dh_fk(const JointVector& q) {
  KDL::Frame X = KDL::Frame::Identity();
  for (std::size_t i = 0; i < kWamDh.size(); ++i) {
    X = X * KDL::Frame::DH(kWamDh[i].a, kWamDh[i].alpha, kWamDh[i].d, q(static_cast<int>(i)));
  }
  return X * KDL::Frame(KDL::Vector(0, 0, kWamToolOffset));
}

KDL::Frame panda_dh_fk(const JointVector& q) {
  KDL::Frame X = KDL::Frame::Identity();
  for (std::size_t i = 0; i < kPandaDh.size(); ++i) {
    X = X * KDL::Frame::DH_Craig1989(kPandaDh[i].a, kPandaDh[i].alpha, kPandaDh[i].d,
                                     q(static_cast<int>(i)));
  }
  X = X * KDL::Frame::DH_Craig1989(kPandaFlange.a, kPandaFlange.alpha, kPandaFlange.d, 0);
  X = X * KDL::Frame(KDL::Rotation::RotZ(-kPi / 4));       // the hand as mounted
  X = X * KDL::Frame(KDL::Vector(0, 0, kPandaTcpOffset));  // panda_hand_tcp
  return X * KDL::Frame(KDL::Rotation::RotZ(kPi / 2));     // x = finger-closing axis
}

double frame_difference(const Pose& X, const KDL::Frame& F) {
  double worst = 0;
  for (int row = 0; row < 3; ++row) {
    worst = std::max(worst, std::abs(X.translation()(row) - F.p(row)));
    for (int col = 0; col < 3; ++col)
      worst = std::max(worst, std::abs(X.linear()(row, col) - F.M(row, col)));
  }
  return worst;
}

TEST(RobotModel, WamUrdfEqualsItsStandardDhTable) {
  const RobotModel wam = load_robot("wam");
  std::mt19937_64 random(7);
  for (int sample = 0; sample < kRandomConfigurations; ++sample) {
    const JointVector q = random_configuration(wam, random);
    ASSERT_LT(frame_difference(forward_kinematics(wam, q), wam_dh_fk(q)), kExact) << q.transpose();
  }
}

TEST(RobotModel, PandaUrdfEqualsItsModifiedDhTable) {
  const RobotModel panda = load_robot("panda");
  std::mt19937_64 random(8);
  for (int sample = 0; sample < kRandomConfigurations; ++sample) {
    const JointVector q = random_configuration(panda, random);
    ASSERT_LT(frame_difference(forward_kinematics(panda, q), panda_dh_fk(q)), kExact)
        << q.transpose();
  }
}

TEST(RobotModel, PandaToolXIsTheHandsFingerAxis) {
  // The fingers of the Franka Hand slide along panda_hand's y: tool x must be that axis.
  const RobotModel tcp =
      RobotModel::from_urdf_file(kRobotsDirectory + "/panda.urdf", "panda_hand_tcp");
  const RobotModel panda = load_robot("panda");
  const JointVector q = panda.home();
  const Pose X_tcp = forward_kinematics(tcp, q);
  const Pose X_tool = forward_kinematics(panda, q);
  EXPECT_LT((X_tool.linear().col(0) - X_tcp.linear().col(1)).norm(), kExact);
  EXPECT_LT((X_tool.linear().col(2) - X_tcp.linear().col(2)).norm(), kExact);
  EXPECT_LT((X_tool.translation() - X_tcp.translation()).norm(), kExact);
}

TEST(RobotModel, WamFacts) {
  const RobotModel wam = load_robot("wam");
  EXPECT_EQ(wam.name(), "wam");
  EXPECT_EQ(wam.base_link(), "wam_base");
  EXPECT_EQ(wam.tool_link(), "tool");
  EXPECT_EQ(wam.dof(), 7);
  EXPECT_THAT(wam.joint_names(), testing::ElementsAre("wam_j1", "wam_j2", "wam_j3", "wam_j4",
                                                      "wam_j5", "wam_j6", "wam_j7"));
  const std::vector<std::pair<double, double>> expected = {
      {-2.6, 2.6}, {-2.0, 2.0}, {-2.8, 2.8}, {-0.9, 3.1}, {-4.76, 1.24}, {-1.6, 1.6}, {-2.2, 2.2}};
  ASSERT_EQ(wam.limits().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(wam.limits()[i].lower, expected[i].first) << i;
    EXPECT_EQ(wam.limits()[i].upper, expected[i].second) << i;
  }
  EXPECT_EQ(wam.p_B_first_joint(), Vec3::Zero());
  EXPECT_NEAR(wam.reach_bound(), std::hypot(0.045, 0.55) + 0.045 + 0.3 + 0.06 + kWamToolOffset,
              kExact);
  // At q = 0 the standard-DH WAM stands straight up with the offsets a3 = -a4 cancelling.
  const Pose X_zero = forward_kinematics(wam, JointVector::Zero(7));
  EXPECT_LT((X_zero.translation() - Vec3(0, 0, 0.55 + 0.3 + 0.06 + kWamToolOffset)).norm(), kExact);
}

TEST(RobotModel, PandaFacts) {
  const RobotModel panda = load_robot("panda");
  EXPECT_EQ(panda.name(), "panda");
  EXPECT_EQ(panda.base_link(), "panda_link0");
  EXPECT_EQ(panda.dof(), 7);
  EXPECT_EQ(panda.joint_names().front(), "panda_joint1");
  EXPECT_EQ(panda.joint_names().back(), "panda_joint7");
  EXPECT_EQ(panda.limits()[3].lower, -3.0718);
  EXPECT_EQ(panda.limits()[3].upper, -0.0698);
  EXPECT_EQ(panda.limits()[5].lower, -0.0175);
  EXPECT_EQ(panda.limits()[5].upper, 3.7525);
  EXPECT_LT((panda.p_B_first_joint() - Vec3(0, 0, 0.333)).norm(), kExact);
  EXPECT_NEAR(panda.reach_bound(),
              0.316 + 0.0825 + std::hypot(0.0825, 0.384) + 0.088 + 0.107 + kPandaTcpOffset, kExact);
}

TEST(RobotModel, HomeIsTheMiddleOfTheLimits) {
  for (const char* model : {"wam", "panda"}) {
    const RobotModel robot = load_robot(model);
    const JointVector home = robot.home();
    ASSERT_EQ(home.size(), robot.dof());
    EXPECT_TRUE(robot.within_limits(home)) << model;
    for (int i = 0; i < robot.dof(); ++i) {
      const JointLimits& limits = robot.limits()[static_cast<std::size_t>(i)];
      EXPECT_EQ(home(i), (limits.lower + limits.upper) / 2) << model << " joint " << i;
    }
  }
}

TEST(RobotModel, WithinLimitsHonoursTheTolerance) {
  const RobotModel wam = load_robot("wam");
  JointVector q = wam.home();
  q(3) = 3.1 + 1e-3;
  EXPECT_FALSE(wam.within_limits(q));
  EXPECT_FALSE(wam.within_limits(q, 1e-4));
  EXPECT_TRUE(wam.within_limits(q, 1e-2));
  q(3) = 3.1;
  EXPECT_TRUE(wam.within_limits(q));
  EXPECT_THROW(wam.within_limits(JointVector::Zero(6)), std::invalid_argument);
}

TEST(RobotModel, ReachBoundBoundsEveryConfiguration) {
  for (const char* model : {"wam", "panda"}) {
    const RobotModel robot = load_robot(model);
    std::mt19937_64 random(11);
    double farthest = 0;
    for (int sample = 0; sample < 2000; ++sample) {
      const Pose X = forward_kinematics(robot, random_configuration(robot, random));
      farthest = std::max(farthest, (X.translation() - robot.p_B_first_joint()).norm());
    }
    EXPECT_LE(farthest, robot.reach_bound()) << model;
    EXPECT_GT(farthest, 0.8 * robot.reach_bound()) << model << ": the bound should not be loose";
  }
}

TEST(RobotModel, WristIsFixedInTheToolFrameAndWithinItsBound) {
  // The last turning joint's origin, found by FK of the chain up to that joint, is the same
  // point of T in every configuration, and no farther from the first joint than wrist_bound:
  // what IK's early give-up relies on.
  for (const char* model : {"wam", "panda"}) {
    const RobotModel robot = load_robot(model);
    const RobotModel::Impl& impl = robot.impl();
    unsigned int last_moving = 0;
    for (unsigned int i = 0; i < impl.chain.getNrOfSegments(); ++i) {
      if (impl.chain.getSegment(i).getJoint().getType() != KDL::Joint::Fixed) last_moving = i;
    }
    KDL::ChainFkSolverPos_recursive fk(impl.chain);
    std::mt19937_64 random(5);
    double farthest = 0;
    for (int sample = 0; sample < 1000; ++sample) {
      const JointVector q = random_configuration(robot, random);
      KDL::JntArray joints(static_cast<unsigned int>(q.size()));
      joints.data = q;
      KDL::Frame wrist;
      ASSERT_GE(fk.JntToCart(joints, wrist, static_cast<int>(last_moving) + 1), 0);
      const Vec3 p_B_wrist(wrist.p.x(), wrist.p.y(), wrist.p.z());
      EXPECT_LT((forward_kinematics(robot, q) * impl.p_T_wrist - p_B_wrist).norm(), 1e-12);
      farthest = std::max(farthest, (p_B_wrist - robot.p_B_first_joint()).norm());
    }
    EXPECT_LE(farthest, impl.wrist_bound) << model;
    EXPECT_LT(impl.wrist_bound, robot.reach_bound()) << model;
  }
}

// Angular velocity from two nearby rotations: the rotation vector of R_plus R_minusᵀ.
Vec3 rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd angle_axis(R);
  return angle_axis.angle() * angle_axis.axis();
}

TEST(RobotModel, JacobianMatchesCentralDifferencesOfFk) {
  for (const char* model : {"wam", "panda"}) {
    const RobotModel robot = load_robot(model);
    std::mt19937_64 random(13);
    for (int sample = 0; sample < 20; ++sample) {
      const JointVector q = random_configuration(robot, random);
      const Jacobian J = jacobian(robot, q);
      ASSERT_EQ(J.cols(), robot.dof());
      for (int i = 0; i < robot.dof(); ++i) {
        JointVector q_plus = q, q_minus = q;
        q_plus(i) += kFiniteStep;
        q_minus(i) -= kFiniteStep;
        const Pose X_plus = forward_kinematics(robot, q_plus);
        const Pose X_minus = forward_kinematics(robot, q_minus);
        const Vec3 linear = (X_plus.translation() - X_minus.translation()) / (2 * kFiniteStep);
        const Vec3 angular =
            rotation_vector(X_plus.linear() * X_minus.linear().transpose()) / (2 * kFiniteStep);
        EXPECT_LT((J.col(i).head<3>() - linear).norm(), kJacobianTolerance)
            << model << " joint " << i;
        EXPECT_LT((J.col(i).tail<3>() - angular).norm(), kJacobianTolerance)
            << model << " joint " << i;
      }
    }
  }
}

TEST(RobotModel, WrongJointVectorSizeThrows) {
  const RobotModel wam = load_robot("wam");
  EXPECT_THROW(forward_kinematics(wam, JointVector::Zero(3)), std::invalid_argument);
  EXPECT_THROW(jacobian(wam, JointVector::Zero(8)), std::invalid_argument);
}

TEST(RobotModel, OtherToolLinkEndsTheChainThere) {
  const RobotModel flange =
      RobotModel::from_urdf_file(kRobotsDirectory + "/wam.urdf", "wam_flange");
  const RobotModel wam = load_robot("wam");
  EXPECT_EQ(flange.tool_link(), "wam_flange");
  const JointVector q = JointVector::Constant(7, 0.3);
  const Pose X_tool = forward_kinematics(wam, q);
  const Pose X_flange = forward_kinematics(flange, q);
  EXPECT_LT((X_flange * Vec3(0, 0, kWamToolOffset) - X_tool.translation()).norm(), kExact);
}

// --- Small URDFs: continuous and prismatic joints, and what is refused. ---

std::string urdf_with_joints(const std::string& joints, const std::string& links = "") {
  return "<robot name=\"toy\"><link name=\"base\"/><link name=\"a\"/><link name=\"tool\"/>" +
         links + joints + "</robot>";
}

const std::string kFixedToTool =
    "<joint name=\"to_tool\" type=\"fixed\"><parent link=\"a\"/><child link=\"tool\"/>"
    "<origin xyz=\"0 0 0.5\"/></joint>";

std::string joint(const std::string& name, const std::string& type, const std::string& inner) {
  return "<joint name=\"" + name + "\" type=\"" + type +
         "\"><parent link=\"base\"/><child link=\"a\"/>" + inner + "</joint>";
}

TEST(RobotModel, ContinuousJointGetsPlusMinusTwoPi) {
  const RobotModel toy = RobotModel::from_urdf_string(
      urdf_with_joints(joint("spin", "continuous", "<axis xyz=\"0 0 1\"/>") + kFixedToTool), "toy");
  ASSERT_EQ(toy.dof(), 1);
  EXPECT_EQ(toy.limits()[0].lower, -2 * kPi);
  EXPECT_EQ(toy.limits()[0].upper, 2 * kPi);
}

TEST(RobotModel, PrismaticJointSlidesAlongItsAxisAndExtendsTheReach) {
  const RobotModel toy = RobotModel::from_urdf_string(
      urdf_with_joints(
          joint("slide", "prismatic",
                "<origin xyz=\"1 0 0\" rpy=\"0 0 1.5707963267948966\"/><axis xyz=\"2 0 0\"/>"
                "<limit lower=\"-0.2\" upper=\"0.7\" effort=\"1\" velocity=\"1\"/>") +
          kFixedToTool),
      "toy");
  ASSERT_EQ(toy.dof(), 1);
  // The axis (normalised) is the child's x, i.e. the base's y after the yaw of π/2.
  const Pose X = forward_kinematics(toy, JointVector::Constant(1, 0.25));
  EXPECT_LT((X.translation() - Vec3(1, 0.25, 0.5)).norm(), kExact);
  EXPECT_LT((toy.p_B_first_joint() - Vec3(1, 0, 0)).norm(), kExact);
  EXPECT_NEAR(toy.reach_bound(), 0.5 + 0.7, kExact);
}

void expect_error(const std::string& urdf, const std::string& message,
                  const std::string& tool = "tool") {
  try {
    RobotModel::from_urdf_string(urdf, "toy.urdf", tool);
    ADD_FAILURE() << "no error, expected: " << message;
  } catch (const RobotModelError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(RobotModelErrors, MalformedXml) {
  expect_error("<robot name=\"toy\"><link name=\"base\"></robot>",
               "toy.urdf: not a valid URDF: XML error at line 1: Error reading end tag.");
}

TEST(RobotModelErrors, NoRobotElement) {
  expect_error("<model name=\"toy\"/>", "toy.urdf: not a valid URDF: no <robot> element");
}

TEST(RobotModelErrors, RevoluteJointWithoutLimit) {
  expect_error(urdf_with_joints(joint("j3", "revolute", "<axis xyz=\"0 0 1\"/>") + kFixedToTool),
               "toy.urdf: joint 'j3': revolute joint without <limit>");
}

TEST(RobotModelErrors, PrismaticJointWithoutLimit) {
  expect_error(urdf_with_joints(joint("s", "prismatic", "<axis xyz=\"0 0 1\"/>") + kFixedToTool),
               "toy.urdf: joint 's': prismatic joint without <limit>");
}

TEST(RobotModelErrors, UnknownToolLink) {
  expect_error(urdf_with_joints(joint("spin", "continuous", "") + kFixedToTool),
               "toy.urdf: unknown tool link 'gripper'", "gripper");
}

TEST(RobotModelErrors, FloatingJointInTheChain) {
  expect_error(urdf_with_joints(joint("free", "floating", "") + kFixedToTool),
               "toy.urdf: joint 'free': floating joint in the chain (only revolute, continuous, "
               "prismatic and fixed joints are supported)");
}

TEST(RobotModelErrors, PlanarJointInTheChain) {
  expect_error(
      urdf_with_joints(
          joint("plane", "planar", "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/>") +
          kFixedToTool),
      "toy.urdf: joint 'plane': planar joint in the chain (only revolute, continuous, "
      "prismatic and fixed joints are supported)");
}

TEST(RobotModelErrors, FloatingJointOffTheChainIsFine) {
  const std::string off_chain =
      "<joint name=\"free\" type=\"floating\"><parent link=\"base\"/><child "
      "link=\"loose\"/></joint>";
  const RobotModel toy = RobotModel::from_urdf_string(
      urdf_with_joints(joint("spin", "continuous", "") + kFixedToTool + off_chain,
                       "<link name=\"loose\"/>"),
      "toy");
  EXPECT_EQ(toy.dof(), 1);
}

TEST(RobotModelErrors, LowerLimitAboveUpper) {
  expect_error(
      urdf_with_joints(
          joint("j", "revolute", "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>") +
          kFixedToTool),
      "toy.urdf: joint 'j': lower limit 1 above upper limit -1");
}

TEST(RobotModelErrors, NoMovingJoint) {
  expect_error(urdf_with_joints(joint("weld", "fixed", "") + kFixedToTool),
               "toy.urdf: no moving joint between 'base' and 'tool'");
}

TEST(RobotModelErrors, MissingFile) {
  try {
    RobotModel::from_urdf_file("/nonexistent/arm.urdf");
    ADD_FAILURE() << "no error";
  } catch (const RobotModelError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/arm.urdf: cannot open file");
  }
}

TEST(RobotModelErrors, UnknownBundledModel) {
  for (const char* name : {"nope", "../robots/wam", ""}) {
    try {
      load_robot(name);
      ADD_FAILURE() << "no error for '" << name << "'";
    } catch (const RobotModelError& e) {
      EXPECT_EQ(std::string(e.what()),
                "unknown robot model '" + std::string(name) + "' (bundled: panda, wam)");
    }
  }
}

}  // namespace
}  // namespace tabula::kinematics
