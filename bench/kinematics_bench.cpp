// IK timings for the bundled arms (issue 4's targets, one core: median under 1 ms per reachable
// pose, under 10 ms to give up).
//
//   IkReachable/<robot>        poses = FK of random joint vectors within limits, seed = home();
//                              counters: median_us, p90_us, max_us (per solve), found (rate),
//                              attempts (mean LMA runs).
//   IkNearbySeed/<robot>       the same poses seeded 0.05 rad (per joint) from a solution, as a
//                              controller moving between close poses seeds them.
//   IkGiveUpInsideReach/<robot> the tool pointing straight out with its wrist 0.99 of the wrist
//                              bound away: past the true reach yet inside both bounds, so every
//                              attempt runs (the worst case of giving up).
//   IkGiveUpWrist/<robot>      0.97 of the reach bound away with the tool pointing back at the
//                              base: the wrist check refuses it before any attempt.
//   IkGiveUpBeyondReach/<robot> 2 m beyond the reach bound: refused before any attempt.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "tabula/kinematics/inverse_kinematics.hpp"
#include "tabula/kinematics/robot_model.hpp"
#include "tabula/kinematics/robot_model_impl.hpp"

namespace {

using tabula::geometry::Pose;
using tabula::geometry::Vec3;
using tabula::kinematics::IkResult;
using tabula::kinematics::IkSolver;
using tabula::kinematics::JointVector;
using tabula::kinematics::RobotModel;

constexpr int kPoseCount = 500;
constexpr std::uint64_t kPoseSeed = 2024;
constexpr double kNearbySeedOffset = 0.05;  // rad per joint
constexpr double kInsideReachFraction = 0.97;
constexpr double kInsideWristFraction = 0.99;
constexpr double kBeyondReachMargin = 2.0;  // m

struct Samples {
  std::vector<JointVector> q;
  std::vector<Pose> poses;
};

Samples sample_poses(const RobotModel& robot) {
  Samples samples;
  std::mt19937_64 random(kPoseSeed);
  for (int i = 0; i < kPoseCount; ++i) {
    samples.q.push_back(tabula::kinematics::random_configuration(robot, random));
    samples.poses.push_back(tabula::kinematics::forward_kinematics(robot, samples.q.back()));
  }
  return samples;
}

double percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
  return values[index];
}

/// Solves the poses in turn (one per iteration) and reports per-solve statistics.
template <typename SeedFor>
void run_solves(benchmark::State& state, const RobotModel& robot, const std::vector<Pose>& poses,
                SeedFor seed_for) {
  IkSolver solver(robot);
  std::vector<double> micros;
  int found = 0;
  long attempts = 0;
  std::size_t next = 0;
  for (auto _ : state) {
    const JointVector seed = seed_for(next);
    const auto start = std::chrono::steady_clock::now();
    const IkResult result = solver.solve(poses[next], seed);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(result.q.data());
    micros.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    found += result.found() ? 1 : 0;
    attempts += result.attempts;
    next = (next + 1) % poses.size();
  }
  const auto solves = static_cast<double>(micros.size());
  state.counters["median_us"] = percentile(micros, 0.5);
  state.counters["p90_us"] = percentile(micros, 0.9);
  state.counters["max_us"] = percentile(micros, 1.0);
  state.counters["found"] = found / solves;
  state.counters["attempts"] = static_cast<double>(attempts) / solves;
}

void IkReachable(benchmark::State& state, const std::string& model) {
  const RobotModel robot = tabula::kinematics::load_robot(model);
  const Samples samples = sample_poses(robot);
  const JointVector home = robot.home();
  run_solves(state, robot, samples.poses, [&](std::size_t) { return home; });
}

void IkNearbySeed(benchmark::State& state, const std::string& model) {
  const RobotModel robot = tabula::kinematics::load_robot(model);
  const Samples samples = sample_poses(robot);
  run_solves(state, robot, samples.poses,
             [&](std::size_t i) { return JointVector(samples.q[i].array() + kNearbySeedOffset); });
}

/// A pose at `distance` from the first joint, horizontally, with the tool's z pointing back.
Pose pose_at(const RobotModel& robot, double distance) {
  Pose X = Pose::Identity();
  X.translation() = robot.p_B_first_joint() + Vec3(distance, 0, 0);
  X.linear() = Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitY()).toRotationMatrix();
  return X;
}

/// The tool pointing out along x, its wrist (the last joint's origin) at `distance`.
Pose wrist_out_at(const RobotModel& robot, double distance) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()).toRotationMatrix();
  X.translation() =
      robot.p_B_first_joint() + Vec3(distance, 0, 0) - X.linear() * robot.impl().p_T_wrist;
  return X;
}

void IkGiveUpInsideReach(benchmark::State& state, const std::string& model) {
  const RobotModel robot = tabula::kinematics::load_robot(model);
  const std::vector<Pose> poses = {
      wrist_out_at(robot, kInsideWristFraction * robot.impl().wrist_bound)};
  const JointVector home = robot.home();
  run_solves(state, robot, poses, [&](std::size_t) { return home; });
}

void IkGiveUpWrist(benchmark::State& state, const std::string& model) {
  const RobotModel robot = tabula::kinematics::load_robot(model);
  const std::vector<Pose> poses = {pose_at(robot, kInsideReachFraction * robot.reach_bound())};
  const JointVector home = robot.home();
  run_solves(state, robot, poses, [&](std::size_t) { return home; });
}

void IkGiveUpBeyondReach(benchmark::State& state, const std::string& model) {
  const RobotModel robot = tabula::kinematics::load_robot(model);
  const std::vector<Pose> poses = {pose_at(robot, robot.reach_bound() + kBeyondReachMargin)};
  const JointVector home = robot.home();
  run_solves(state, robot, poses, [&](std::size_t) { return home; });
}

BENCHMARK_CAPTURE(IkReachable, wam, std::string("wam"))
    ->Iterations(kPoseCount)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(IkReachable, panda, std::string("panda"))
    ->Iterations(kPoseCount)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(IkNearbySeed, wam, std::string("wam"))
    ->Iterations(kPoseCount)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(IkNearbySeed, panda, std::string("panda"))
    ->Iterations(kPoseCount)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(IkGiveUpInsideReach, wam, std::string("wam"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(IkGiveUpInsideReach, panda, std::string("panda"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(IkGiveUpWrist, wam, std::string("wam"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(IkGiveUpWrist, panda, std::string("panda"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(IkGiveUpBeyondReach, wam, std::string("wam"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(IkGiveUpBeyondReach, panda, std::string("panda"))->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
