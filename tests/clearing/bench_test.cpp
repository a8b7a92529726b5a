// Benchmarks of the closed loop (clearing/bench): the nearest-rank percentile, the classes of
// the reasons objects are left, and the statistics of a few small generated tables (the totals
// are the sums of the runs; any number of jobs gives the same runs).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "support/bundled_scenes.hpp"
#include "tabula/clearing/bench.hpp"
#include "tabula/kinematics/robot_model.hpp"
#include "tabula/scene/generate.hpp"
#include "tabula/scene/scene_io.hpp"

namespace tabula::clearing {
namespace {

std::vector<BenchTable> generated_tables(int count, int objects, std::uint64_t first_seed) {
  std::vector<BenchTable> tables;
  for (int i = 0; i < count; ++i) {
    scene::GenerateOptions options;
    options.objects = objects;
    options.seed = first_seed + i;
    tables.push_back({scene::generate_scene(options), options.seed, ""});
  }
  return tables;
}

TEST(Percentile, NearestRankOnAKnownList) {
  // The textbook example of the nearest-rank method: 15, 20, 35, 40, 50.
  const std::vector<double> values = {50, 15, 40, 20, 35};
  EXPECT_EQ(percentile_nearest_rank(values, 0), 15);
  EXPECT_EQ(percentile_nearest_rank(values, 5), 15);
  EXPECT_EQ(percentile_nearest_rank(values, 30), 20);
  EXPECT_EQ(percentile_nearest_rank(values, 40), 20);
  EXPECT_EQ(percentile_nearest_rank(values, 50), 35);
  EXPECT_EQ(percentile_nearest_rank(values, 95), 50);
  EXPECT_EQ(percentile_nearest_rank(values, 100), 50);
  EXPECT_EQ(percentile_nearest_rank({}, 95), 0);
  std::vector<double> hundred(100);
  std::iota(hundred.begin(), hundred.end(), 1.0);  // 1..100
  std::reverse(hundred.begin(), hundred.end());
  EXPECT_EQ(percentile_nearest_rank(hundred, 95), 95);
  std::vector<double> twenty(20);
  std::iota(twenty.begin(), twenty.end(), 1.0);  // 1..20: ⌈0.95 · 20⌉ = 19
  EXPECT_EQ(percentile_nearest_rank(twenty, 95), 19);
  const TimeSummary t = summarize_times(twenty);
  EXPECT_EQ(t.count, 20u);
  EXPECT_DOUBLE_EQ(t.mean, 10.5);
  EXPECT_EQ(t.p95, 19);
  EXPECT_EQ(t.max, 20);
}

TEST(ReasonClass, ObjectIdsBecomeXAndDetailsAfterAColonGo) {
  const std::vector<std::string> ids = {"box1", "box9", "cyl3"};
  EXPECT_EQ(reason_class("blocked by box1, box9", ids), "blocked by X");
  EXPECT_EQ(reason_class("blocked by cyl3", ids), "blocked by X");
  EXPECT_EQ(reason_class("grasp unreachable, blocked by box9", ids),
            "grasp unreachable, blocked by X");
  EXPECT_EQ(reason_class("grasp unreachable", ids), "grasp unreachable");
  EXPECT_EQ(reason_class("ungraspable: 0.12 m wide, the gripper opens 0.08 m", ids),
            "ungraspable");
  // Only whole ids: box10 is not box1.
  EXPECT_EQ(reason_class("blocked by box10", ids), "blocked by box10");
}

TEST(Bench, TotalsAreTheSumsOfTheRuns) {
  const std::vector<BenchTable> tables = generated_tables(3, 5, 101);
  BenchOptions options;
  std::vector<int> progress;
  options.progress = [&progress](int done, int total) {
    EXPECT_EQ(total, 3);
    progress.push_back(done);
  };
  const BenchStatistics s = run_bench(tables, options);
  EXPECT_THAT(progress, ::testing::ElementsAre(1, 2, 3));
  ASSERT_EQ(s.runs.size(), 3u);
  EXPECT_EQ(s.tables, 3u);
  std::uint64_t objects = 0, removed = 0, actions = 0, pushes = 0, grasps = 0, replans = 0,
                lazy = 0, eager = 0, left = 0;
  std::size_t cleared = 0, decisions = 0;
  double max_ms = 0, sum_ms = 0;
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    const BenchRun& r = s.runs[i];
    EXPECT_EQ(r.index, i);
    EXPECT_EQ(r.seed, 101 + i);
    EXPECT_EQ(r.objects, 5);
    EXPECT_EQ(r.removed + static_cast<int>(r.left.size()), r.objects);
    EXPECT_EQ(r.left_classes.size(), r.left.size());
    EXPECT_EQ(r.actions, r.pushes + r.grasps);
    EXPECT_GE(r.grasps, r.removed);  // every object removed was grasped
    EXPECT_LE(r.ik_lazy, r.ik_eager);
    EXPECT_EQ(r.decision.count, r.decision_ms.size());
    EXPECT_GE(r.decision_ms.size(), static_cast<std::size_t>(r.actions));
    objects += r.objects;
    removed += r.removed;
    actions += r.actions;
    pushes += r.pushes;
    grasps += r.grasps;
    replans += r.replans;
    lazy += r.ik_lazy;
    eager += r.ik_eager;
    left += r.left.size();
    cleared += r.status == ClearingStatus::Cleared ? 1 : 0;
    decisions += r.decision_ms.size();
    for (const double ms : r.decision_ms) sum_ms += ms;
    max_ms = std::max(max_ms, r.decision.max);
  }
  EXPECT_EQ(s.objects, 15u);
  EXPECT_EQ(s.objects, objects);
  EXPECT_EQ(s.objects_removed, removed);
  EXPECT_EQ(s.actions, actions);
  EXPECT_EQ(s.pushes, pushes);
  EXPECT_EQ(s.grasps, grasps);
  EXPECT_EQ(s.replans, replans);
  EXPECT_EQ(s.ik_lazy, lazy);
  EXPECT_EQ(s.ik_eager, eager);
  EXPECT_EQ(s.tables_cleared, cleared);
  std::uint64_t by_reason = 0;
  for (const auto& [reason, count] : s.objects_left_by_reason) by_reason += count;
  EXPECT_EQ(by_reason, left);
  EXPECT_EQ(s.decision.count, decisions);
  EXPECT_DOUBLE_EQ(s.decision.max, max_ms);
  EXPECT_NEAR(s.decision.mean, sum_ms / decisions, 1e-9);
  EXPECT_GT(s.decision.max, 0);
  EXPECT_LE(s.decision.p95, s.decision.max);
}

TEST(Bench, TwoJobsGiveTheRunsOfOne) {
  const std::vector<BenchTable> tables = generated_tables(4, 5, 7);
  BenchOptions options;
  options.push_noise = 0.05;  // the noise is seeded per table, not per thread
  options.noise_seed = 3;
  options.clearing.decision_budget_s = 60;  // never reached: past it, plans depend on speed
  const BenchStatistics one = run_bench(tables, options);
  options.jobs = 2;
  // The tables made by the workers as their runs start, at the same time.
  const BenchStatistics two = run_bench(
      tables.size(), [](std::size_t i) { return generated_tables(1, 5, 7 + i).front(); }, options);
  ASSERT_EQ(two.runs.size(), one.runs.size());
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    const BenchRun &a = one.runs[i], &b = two.runs[i];
    EXPECT_EQ(b.index, a.index);
    EXPECT_EQ(b.seed, a.seed);
    EXPECT_EQ(b.removed, a.removed);
    EXPECT_EQ(b.actions, a.actions);
    EXPECT_EQ(b.pushes, a.pushes);
    EXPECT_EQ(b.replans, a.replans);
    EXPECT_EQ(b.ik_lazy, a.ik_lazy);
    EXPECT_EQ(b.status, a.status);
    EXPECT_EQ(b.left_classes, a.left_classes);
    EXPECT_EQ(b.decision_ms.size(), a.decision_ms.size());
  }
  EXPECT_EQ(two.objects_left_by_reason, one.objects_left_by_reason);
}

TEST(Bench, ObjectsLeftAreCountedByReason) {
  // beyond_reach.json: objects the arm cannot reach are left, each with its reason.
  const scene::Scene scene = scene::read_scene_file(test::bundled_scene_path("beyond_reach.json"));
  const BenchStatistics s = run_bench({{scene, 0, "beyond_reach.json"}}, {});
  ASSERT_EQ(s.runs.size(), 1u);
  EXPECT_EQ(s.runs[0].file, "beyond_reach.json");
  EXPECT_EQ(s.tables_cleared, 0u);
  EXPECT_LT(s.objects_removed, s.objects);
  ASSERT_FALSE(s.objects_left_by_reason.empty());
  std::uint64_t by_reason = 0;
  for (const auto& [reason, count] : s.objects_left_by_reason) {
    by_reason += count;
    EXPECT_EQ(reason.find(':'), std::string::npos) << reason;
  }
  EXPECT_EQ(by_reason, s.objects - s.objects_removed);
}

TEST(Bench, ARunsExceptionIsRethrownAfterTheWorkersStop) {
  std::vector<BenchTable> tables = generated_tables(3, 5, 101);
  tables[1].scene.robot.model = "no-such-robot";
  BenchOptions options;
  options.jobs = 2;
  EXPECT_THROW(run_bench(tables, options), kinematics::RobotModelError);
}

}  // namespace
}  // namespace tabula::clearing
