// tabula::clearing — benchmarks of the closed loop: clear a list of tables, each on its own
// (its own executor, planning context and reachability checker: run_clearing builds them), and
// aggregate what happened: tables cleared, objects removed, objects left by reason, actions,
// IK checks and decision times.
//
// Tables can be cleared in parallel (BenchOptions::jobs); the runs are independent and the
// results are kept in the tables' order, so everything but the times is the same for any
// number of jobs (as long as no decision reaches its time budget: past it, the planner turns
// greedy and the plan depends on the machine's speed; BenchRun::greedy_decisions counts them).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/scene/scene.hpp"
#include "tabula/scene/scene_io.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace tabula::clearing {

/// One table of a benchmark: the scene and where it came from (a generator seed or a file).
struct BenchTable {
  scene::Scene scene;
  std::uint64_t seed = 0;  ///< the generator's seed (meaningful when file is empty)
  std::string file;        ///< the scene file; empty for a generated table
  /// The table's index in the whole benchmark (BenchRun::index, the push noise's seed
  /// noise_seed + index): a shard's tables keep the indices of the full run. -1: its position in
  /// the list run_bench is given.
  std::int64_t index = -1;
  /// The scene file's camera (scene_io.hpp), for a loop that plans on what a camera sees
  /// (`bench clear --perceive`); std::nullopt: none in the file, or a generated table.
  std::optional<scene::SceneCamera> camera = std::nullopt;
};

/// What a table's run saw, for a record of it (BenchOptions::record): the scene observed before
/// each executed step (observed[k] before steps[k]) and the result (final_scene after the last).
struct BenchTrace {
  const BenchTable& table;
  std::size_t index;  ///< the table's index (BenchRun::index)
  const std::vector<scene::Scene>& observed;
  const ClearingResult& result;
};

struct BenchOptions {
  ClearingOptions clearing;
  /// Push noise σ of the kinematic executor; table i's noise is seeded with noise_seed + i.
  double push_noise = 0;
  std::uint64_t noise_seed = 0;
  /// The executor of each table, given the table (its world: table.scene; its camera) and the
  /// kinematic executor's options (push noise and its seed, as above); empty:
  /// sim::KinematicExecutor. Called from the worker threads: it must be safe to call
  /// concurrently (sim::make_executor is).
  std::function<std::unique_ptr<sim::Executor>(const BenchTable& table,
                                               const sim::KinematicOptions& kinematic)>
      make_executor;
  /// Tables cleared at the same time (threads); at least 1.
  int jobs = 1;
  /// Called after each table, with the tables finished and the total; serialised (never two
  /// calls at once), from the thread that finished the table. May be empty.
  std::function<void(int done, int total)> progress;
  /// Called after each table with what its run saw (e.g. to write its poses per step); from the
  /// worker threads, at the same time for different tables. An exception is one of the run's.
  /// Empty: the observed scenes are not kept.
  std::function<void(const BenchTrace&)> record;
};

/// Decision times, ms: mean, p95 (nearest rank, see percentile_nearest_rank) and max; all 0
/// when there are no decisions.
struct TimeSummary {
  double mean = 0;
  double p95 = 0;
  double max = 0;
  std::size_t count = 0;
};

/// The nearest-rank percentile of `values` (any order): the smallest value v such that at least
/// p % of the values are ≤ v, i.e. the ⌈p/100 · n⌉-th smallest (the smallest for p = 0).
/// 0 for an empty list. p in [0, 100].
double percentile_nearest_rank(std::vector<double> values, double p);

/// Mean, nearest-rank p95 and max of `values`.
TimeSummary summarize_times(const std::vector<double>& values);

/// The class of a reason an object was left: the reason up to its first ':' (what follows is
/// the detail of one object: sizes, distances), with each of `ids` (the table's object ids)
/// replaced by "X" and a list of them ("X, X, X") by one "X":
/// "blocked by box1, box9" → "blocked by X"; "ungraspable: 0.12 m wide" → "ungraspable".
std::string reason_class(const std::string& reason, const std::vector<std::string>& ids);

/// One table's run.
struct BenchRun {
  std::size_t index = 0;  ///< in the list of tables
  std::uint64_t seed = 0;
  std::string file;
  int objects = 0;        ///< goal objects (every object of the table)
  int removed = 0;        ///< goal objects no longer on the table
  int actions = 0;        ///< executed actions
  int pushes = 0;
  int grasps = 0;
  std::uint64_t replans = 0;
  std::uint64_t ik_lazy = 0;       ///< IK checks made (Algorithm 1: first actions only)
  std::uint64_t ik_eager = 0;      ///< an eager check of every action, results kept
  std::uint64_t ik_eager_all = 0;  ///< an eager check of every action at every step
  int greedy_decisions = 0;        ///< plans found greedily past the time budget
  /// Plans past the time budget that are the rest of the decision before's (an incumbent).
  int incumbent_decisions = 0;
  ClearingStatus status = ClearingStatus::Cleared;
  std::vector<LeftObject> left;    ///< objects left on the table, with the loop's reasons
  std::vector<std::string> left_classes;  ///< reason_class of each of `left`
  std::vector<std::string> fell_off;
  int pushes_losing = 0;     ///< pushes after which an object was off the table
  int grasp_failures = 0;    ///< grasps whose object was still on the table after them
  int outcome_differed = 0;  ///< steps with StepRecord::outcome_differs not empty
  int failed_actions = 0;    ///< steps the executor reported failed (StepRecord::failed)
  double simulated_s = 0;    ///< simulated time of the run's actions (physical executors)
  double wall_s = 0;         ///< the table's wall time (run_bench: the whole run_clearing)
  std::vector<double> decision_ms;  ///< every decision (steps and the final one), in order
  TimeSummary decision;
};

struct BenchStatistics {
  std::size_t tables = 0;
  std::size_t tables_cleared = 0;  ///< status cleared
  std::uint64_t objects = 0;
  std::uint64_t objects_removed = 0;
  /// reason_class of each object left → how many.
  std::map<std::string, std::uint64_t> objects_left_by_reason;
  std::uint64_t actions = 0;
  std::uint64_t pushes = 0;
  std::uint64_t grasps = 0;
  std::uint64_t replans = 0;
  std::uint64_t ik_lazy = 0;
  std::uint64_t ik_eager = 0;
  std::uint64_t ik_eager_all = 0;
  std::uint64_t greedy_decisions = 0;
  std::uint64_t incumbent_decisions = 0;
  std::uint64_t fell_off = 0;
  std::uint64_t pushes_losing = 0;
  std::uint64_t grasp_failures = 0;
  std::uint64_t outcome_differed = 0;
  std::uint64_t failed_actions = 0;
  double simulated_s = 0;  ///< sum over the tables
  TimeSummary table_wall_s;  ///< per table wall times, s (mean, p95, max)
  TimeSummary decision;  ///< over the decisions of every table together
  std::vector<BenchRun> runs;  ///< in the tables' order
};

/// Summarises one table's result; `ids`: the table's object ids (for reason_class).
BenchRun summarize_run(const ClearingResult& result, const std::vector<std::string>& ids);

/// Aggregates `runs` (kept in their order): sums, reasons by class, decision times pooled.
BenchStatistics aggregate(std::vector<BenchRun> runs);

/// Clears every table (kinematic executor, options.push_noise) and aggregates. An exception of
/// a run (e.g. kinematics::RobotModelError for an unknown robot.model) is rethrown after every
/// worker has stopped: the first table's, in the tables' order; the tables not started yet are
/// skipped.
BenchStatistics run_bench(const std::vector<BenchTable>& tables, const BenchOptions& options);

/// The same for `count` tables made when their run starts, by `make_table(i)` (called from the
/// workers, at the same time for different i: it must be safe to call so), so that only the
/// tables being cleared are in memory. An exception of `make_table` is one of the run's.
BenchStatistics run_bench(std::size_t count,
                          const std::function<BenchTable(std::size_t index)>& make_table,
                          const BenchOptions& options);

}  // namespace tabula::clearing
