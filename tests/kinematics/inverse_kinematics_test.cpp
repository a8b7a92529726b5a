// IkSolver: round trips FK(IK(pose)) = pose over poses sampled from FK of random joint vectors,
// limits never violated, refusals (beyond reach: no attempt; impossible orientation: every
// attempt), determinism, seeds.
//
// The time budget is raised to a minute in these tests: it is a wall-clock guard, and a loaded
// machine (sanitizers, parallel tests) must not change which attempts run.
#include "tabula/kinematics/inverse_kinematics.hpp"
#include "tabula/kinematics/robot_model_impl.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <iostream>
#include <numbers>
#include <random>
#include <string>

namespace tabula::kinematics {
namespace {

using geometry::Pose;
using geometry::Vec3;

constexpr int kSampledPoses = 600;
constexpr double kRequiredFoundRate = 0.99;
constexpr double kRoundTripTolerance = 1e-6;
constexpr double kNoClock = 60;  // s

IkOptions test_options() {
  IkOptions options;
  options.time_budget_s = kNoClock;
  return options;
}

double rotation_angle(const Pose& A, const Pose& B) {
  return Eigen::AngleAxisd(A.linear().transpose() * B.linear()).angle();
}

/// The tool pointing back at the first joint from `distance` away along B's x.
Pose pointing_back_at(const RobotModel& robot, double distance) {
  Pose X = Pose::Identity();
  X.translation() = robot.p_B_first_joint() + Vec3(distance, 0, 0);
  X.linear() = Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitY()).toRotationMatrix();
  return X;
}

/// The tool pointing straight out along x with the wrist (the last joint's origin) at
/// `wrist_distance` from the first joint: past the arm's true reach yet inside both bounds when
/// wrist_distance is just under the wrist bound.
Pose wrist_out_at(const RobotModel& robot, double wrist_distance) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()).toRotationMatrix();
  const Vec3 p_B_wrist = robot.p_B_first_joint() + Vec3(wrist_distance, 0, 0);
  X.translation() = p_B_wrist - X.linear() * robot.impl().p_T_wrist;
  return X;
}

class IkOnBundledRobots : public testing::TestWithParam<std::string> {};

TEST_P(IkOnBundledRobots, RoundTripsSampledReachablePosesWithinLimits) {
  const RobotModel robot = load_robot(GetParam());
  IkSolver solver(robot, test_options());
  std::mt19937_64 random(2024);
  int found = 0;
  for (int sample = 0; sample < kSampledPoses; ++sample) {
    const Pose target = forward_kinematics(robot, random_configuration(robot, random));
    const IkResult result = solver.solve(target, robot.home());
    ASSERT_GE(result.attempts, 1);
    ASSERT_LE(result.attempts, solver.options().max_attempts);
    if (!result.found()) continue;
    ++found;
    ASSERT_EQ(result.q.size(), robot.dof());
    ASSERT_TRUE(robot.within_limits(result.q))
        << "sample " << sample << ": " << result.q.transpose();
    const Pose reached = forward_kinematics(robot, result.q);
    ASSERT_LT((reached.translation() - target.translation()).norm(), kRoundTripTolerance) << sample;
    ASSERT_LT(rotation_angle(reached, target), kRoundTripTolerance) << sample;
    // What the result reports is what FK gives, and within the tolerances.
    EXPECT_NEAR(result.position_error, (reached.translation() - target.translation()).norm(),
                1e-12);
    EXPECT_LE(result.position_error, solver.options().position_tolerance);
    EXPECT_LE(result.orientation_error, solver.options().orientation_tolerance);
  }
  const double rate = static_cast<double>(found) / kSampledPoses;
  std::cout << GetParam() << ": found " << found << " of " << kSampledPoses << " sampled poses ("
            << 100 * rate << "%)\n";
  RecordProperty("found_rate", std::to_string(rate));
  EXPECT_GE(rate, kRequiredFoundRate);
}

TEST_P(IkOnBundledRobots, SeedNearASolutionFindsOneNearIt) {
  // As a controller moving between close poses seeds them: 0.05 rad from the sampled joints.
  const RobotModel robot = load_robot(GetParam());
  IkSolver solver(robot, test_options());
  std::mt19937_64 random(99);
  for (int sample = 0; sample < 100; ++sample) {
    const JointVector q = random_configuration(robot, random);
    const JointVector seed = (q.array() + 0.05).matrix();
    const IkResult result = solver.solve(forward_kinematics(robot, q), seed);
    ASSERT_TRUE(result.found()) << "sample " << sample;
    EXPECT_TRUE(robot.within_limits(result.q));
  }
}

TEST_P(IkOnBundledRobots, SeedThatSolvesIsReturnedInOneAttempt) {
  const RobotModel robot = load_robot(GetParam());
  IkSolver solver(robot, test_options());
  const JointVector home = robot.home();
  const IkResult result = solver.solve(forward_kinematics(robot, home), home);
  ASSERT_TRUE(result.found());
  EXPECT_EQ(result.attempts, 1);
  EXPECT_LT((result.q - home).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_P(IkOnBundledRobots, SeedOutsideTheLimitsIsClamped) {
  const RobotModel robot = load_robot(GetParam());
  IkSolver solver(robot, test_options());
  const Pose target = forward_kinematics(robot, robot.home());
  const IkResult result = solver.solve(target, JointVector::Constant(robot.dof(), 100.0));
  ASSERT_TRUE(result.found());
  EXPECT_TRUE(robot.within_limits(result.q));
}

TEST_P(IkOnBundledRobots, BeyondReachIsNotFoundWithoutAnAttempt) {
  const RobotModel robot = load_robot(GetParam());
  IkSolver solver(robot, test_options());
  for (const double beyond : {2.0, 0.01}) {
    Pose target = Pose::Identity();
    target.translation() = robot.p_B_first_joint() + Vec3(0, robot.reach_bound() + beyond, 0);
    const IkResult result = solver.solve(target, robot.home());
    EXPECT_FALSE(result.found());
    EXPECT_EQ(result.attempts, 0);
    EXPECT_TRUE(result.q.size() == 0);
    EXPECT_NEAR(result.position_error, beyond, 1e-12);
  }
}

TEST_P(IkOnBundledRobots, ImpossibleOrientationInsideTheReachBoundIsCaughtByTheWrist) {
  // Almost stretched out, the tool cannot point back at the base: its wrist would have to be
  // farther out than the links reach, which IK sees without an attempt.
  const RobotModel robot = load_robot(GetParam());
  IkSolver solver(robot, test_options());
  const Pose target = pointing_back_at(robot, 0.97 * robot.reach_bound());
  ASSERT_LT((target.translation() - robot.p_B_first_joint()).norm(), robot.reach_bound());
  const IkResult result = solver.solve(target, robot.home());
  EXPECT_FALSE(result.found());
  EXPECT_EQ(result.attempts, 0);
  EXPECT_GT(result.position_error, 0);
}

TEST_P(IkOnBundledRobots, UnreachablePoseInsideBothBoundsRunsEveryAttempt) {
  const RobotModel robot = load_robot(GetParam());
  IkSolver solver(robot, test_options());
  const Pose target = wrist_out_at(robot, 0.99 * robot.impl().wrist_bound);
  const IkResult result = solver.solve(target, robot.home());
  EXPECT_FALSE(result.found());
  EXPECT_EQ(result.attempts, solver.options().max_attempts);
  EXPECT_GT(result.position_error + result.orientation_error, 1e-3);  // of the best attempt
}

TEST_P(IkOnBundledRobots, SameSolveTwiceGivesBitIdenticalJoints) {
  const RobotModel robot = load_robot(GetParam());
  IkSolver solver(robot, test_options());
  IkSolver other_solver(robot, test_options());
  std::mt19937_64 random(5);
  for (int sample = 0; sample < 20; ++sample) {
    const Pose target = forward_kinematics(robot, random_configuration(robot, random));
    const IkResult first = solver.solve(target, robot.home());
    const IkResult second = solver.solve(target, robot.home());
    const IkResult third = other_solver.solve(target, robot.home());
    ASSERT_EQ(first.found(), second.found());
    ASSERT_EQ(first.attempts, second.attempts);
    ASSERT_EQ(first.attempts, third.attempts);
    ASSERT_EQ(first.q.size(), second.q.size());
    ASSERT_EQ(first.q.size(), third.q.size());
    const auto bytes = static_cast<std::size_t>(first.q.size()) * sizeof(double);
    EXPECT_EQ(std::memcmp(first.q.data(), second.q.data(), bytes), 0) << sample;
    EXPECT_EQ(std::memcmp(first.q.data(), third.q.data(), bytes), 0) << sample;
  }
}

TEST_P(IkOnBundledRobots, OtherSeedsGiveOtherRestarts) {
  // A pose that the seed (home) does not solve at once: restarts matter, and follow the seed.
  const RobotModel robot = load_robot(GetParam());
  IkOptions options = test_options();
  IkSolver solver_1(robot, options);
  options.seed = 2;
  IkSolver solver_2(robot, options);
  std::mt19937_64 random(17);
  int differing = 0;
  for (int sample = 0; sample < 20; ++sample) {
    const Pose target = forward_kinematics(robot, random_configuration(robot, random));
    const IkResult a = solver_1.solve(target, robot.home());
    const IkResult b = solver_2.solve(target, robot.home());
    if (a.attempts > 1 && b.attempts > 1 && a.found() && b.found() && a.q != b.q) ++differing;
  }
  EXPECT_GT(differing, 0);
}

std::string robot_name(const testing::TestParamInfo<std::string>& param_info) {
  return param_info.param;
}

INSTANTIATE_TEST_SUITE_P(Bundled, IkOnBundledRobots, testing::Values("wam", "panda"), robot_name);

TEST(IkSolver, TimeBudgetEndsTheSearch) {
  // A budget far below one attempt's time: the first attempt always runs, then the clock stops.
  const RobotModel wam = load_robot("wam");
  IkOptions options;
  options.time_budget_s = 1e-9;
  IkSolver solver(wam, options);
  const IkResult result = solver.solve(wrist_out_at(wam, 0.99 * wam.impl().wrist_bound), wam.home());
  EXPECT_FALSE(result.found());
  EXPECT_EQ(result.attempts, 1);
}

TEST(IkSolver, RejectsBadOptionsAndSeeds) {
  const RobotModel wam = load_robot("wam");
  IkOptions no_attempts;
  no_attempts.max_attempts = 0;
  EXPECT_THROW(IkSolver(wam, no_attempts), std::invalid_argument);
  IkOptions no_tolerance;
  no_tolerance.position_tolerance = 0;
  EXPECT_THROW(IkSolver(wam, no_tolerance), std::invalid_argument);
  IkSolver solver(wam);
  EXPECT_THROW(solver.solve(Pose::Identity(), JointVector::Zero(6)), std::invalid_argument);
}

TEST(IkSolver, ContinuousJointSolutionsAreWrappedIntoTheirLimits) {
  // A one-joint arm turning about z with the tool 1 m out along x: the angle of the target
  // direction, whatever multiple of 2π LMA lands on, comes back within ±2π.
  const RobotModel spinner = RobotModel::from_urdf_string(
      "<robot name=\"spinner\"><link name=\"base\"/><link name=\"arm\"/><link name=\"tool\"/>"
      "<joint name=\"spin\" type=\"continuous\"><parent link=\"base\"/><child link=\"arm\"/>"
      "<axis xyz=\"0 0 1\"/></joint>"
      "<joint name=\"out\" type=\"fixed\"><parent link=\"arm\"/><child link=\"tool\"/>"
      "<origin xyz=\"1 0 0\"/></joint></robot>",
      "spinner");
  IkSolver solver(spinner, test_options());
  const double angle = 3.0;
  const Pose target = forward_kinematics(spinner, JointVector::Constant(1, angle));
  const IkResult result = solver.solve(target, JointVector::Constant(1, -6.0));
  ASSERT_TRUE(result.found());
  EXPECT_TRUE(spinner.within_limits(result.q));
  const double turns = (result.q(0) - angle) / (2 * std::numbers::pi);
  EXPECT_NEAR(turns, std::round(turns), 1e-9);
}

}  // namespace
}  // namespace tabula::kinematics
