#include "tabula/clearing/bench.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <set>
#include <string_view>
#include <system_error>
#include <thread>

namespace tabula::clearing {
namespace {

/// The percentile the summaries report.
constexpr double kSummaryPercentile = 95;

/// Characters that end an object id in a reason ("blocked by box1, box9 (…)").
bool ends_word(char c) { return c == ' ' || c == ',' || c == ';' || c == '(' || c == ')'; }

/// Replaces every "X, X" and "X and X" by "X" until none is left.
std::string collapse_lists(std::string text) {
  for (const std::string_view list : {"X, X", "X and X"}) {
    for (std::size_t at = text.find(list); at != std::string::npos; at = text.find(list)) {
      text.replace(at, list.size(), "X");
    }
  }
  return text;
}

}  // namespace

double percentile_nearest_rank(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(std::clamp(p, 0.0, 100.0) / 100.0 * values.size());
  const std::size_t index = rank < 1 ? 0 : static_cast<std::size_t>(rank) - 1;
  return values[std::min(index, values.size() - 1)];
}

TimeSummary summarize_times(const std::vector<double>& values) {
  TimeSummary t;
  t.count = values.size();
  if (values.empty()) return t;
  t.mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  t.p95 = percentile_nearest_rank(values, kSummaryPercentile);
  t.max = *std::max_element(values.begin(), values.end());
  return t;
}

std::string reason_class(const std::string& reason, const std::vector<std::string>& ids) {
  const std::string head = reason.substr(0, reason.find(':'));
  const std::set<std::string_view> id_set(ids.begin(), ids.end());
  std::string out;
  std::size_t i = 0;
  while (i < head.size()) {
    if (ends_word(head[i])) {
      out += head[i++];
      continue;
    }
    std::size_t end = i;
    while (end < head.size() && !ends_word(head[end])) ++end;
    const std::string_view word(head.data() + i, end - i);
    out += id_set.count(word) != 0 ? std::string_view("X") : word;
    i = end;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return collapse_lists(out);
}

BenchRun summarize_run(const ClearingResult& result, const std::vector<std::string>& ids) {
  BenchRun run;
  run.objects = static_cast<int>(result.goal.size());
  run.removed = run.objects - static_cast<int>(result.left.size());
  run.actions = static_cast<int>(result.steps.size());
  const auto add_decision = [&run](const StepRecord& s) {
    run.decision_ms.push_back(s.decision_ms);
    run.greedy_decisions += s.optimal || s.from_incumbent ? 0 : 1;
    run.incumbent_decisions += s.from_incumbent ? 1 : 0;
  };
  for (const StepRecord& s : result.steps) {
    run.pushes += s.action == "push" ? 1 : 0;
    run.grasps += s.action == "grasp" ? 1 : 0;
    run.pushes_losing += s.action == "push" && !s.fell_off.empty() ? 1 : 0;
    run.grasp_failures +=
        s.action == "grasp" && std::find(s.outcome_differs.begin(), s.outcome_differs.end(),
                                         s.object_id) != s.outcome_differs.end()
            ? 1
            : 0;
    run.outcome_differed += s.outcome_differs.empty() ? 0 : 1;
    run.failed_actions += s.failed ? 1 : 0;
    add_decision(s);
  }
  run.simulated_s = result.simulated_s;
  if (result.final_decision.index != 0) add_decision(result.final_decision);
  run.replans = result.replans;
  run.ik_lazy = result.ik_checks;
  run.ik_eager = result.eager_checks;
  run.ik_eager_all = result.eager_checks_all;
  run.status = result.status;
  run.left = result.left;
  for (const LeftObject& o : run.left) run.left_classes.push_back(reason_class(o.reason, ids));
  run.fell_off = result.fell_off;
  run.decision = summarize_times(run.decision_ms);
  return run;
}

BenchStatistics aggregate(std::vector<BenchRun> runs) {
  BenchStatistics s;
  std::vector<double> decisions;
  std::vector<double> table_wall;
  for (const BenchRun& r : runs) {
    ++s.tables;
    s.tables_cleared += r.status == ClearingStatus::Cleared ? 1 : 0;
    s.objects += r.objects;
    s.objects_removed += r.removed;
    for (const std::string& c : r.left_classes) ++s.objects_left_by_reason[c];
    s.actions += r.actions;
    s.pushes += r.pushes;
    s.grasps += r.grasps;
    s.replans += r.replans;
    s.ik_lazy += r.ik_lazy;
    s.ik_eager += r.ik_eager;
    s.ik_eager_all += r.ik_eager_all;
    s.greedy_decisions += r.greedy_decisions;
    s.incumbent_decisions += r.incumbent_decisions;
    s.fell_off += r.fell_off.size();
    s.pushes_losing += r.pushes_losing;
    s.grasp_failures += r.grasp_failures;
    s.outcome_differed += r.outcome_differed;
    s.failed_actions += r.failed_actions;
    s.simulated_s += r.simulated_s;
    table_wall.push_back(r.wall_s);
    decisions.insert(decisions.end(), r.decision_ms.begin(), r.decision_ms.end());
  }
  s.decision = summarize_times(decisions);
  s.table_wall_s = summarize_times(table_wall);
  s.runs = std::move(runs);
  return s;
}

BenchStatistics run_bench(const std::vector<BenchTable>& tables, const BenchOptions& options) {
  return run_bench(
      tables.size(), [&tables](std::size_t i) { return tables[i]; }, options);
}

BenchStatistics run_bench(std::size_t count,
                          const std::function<BenchTable(std::size_t index)>& make_table,
                          const BenchOptions& options) {
  const std::size_t n = count;
  std::vector<BenchRun> runs(n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex progress_mutex;
  int done = 0;

  const auto work = [&] {
    for (std::size_t i = next++; i < n && !failed; i = next++) {
      try {
        const BenchTable table = make_table(i);
        const std::size_t index = table.index >= 0 ? static_cast<std::size_t>(table.index) : i;
        const auto table_start = std::chrono::steady_clock::now();
        sim::KinematicOptions sim_options;
        sim_options.push_noise = options.push_noise;
        sim_options.seed = options.noise_seed + index;
        const std::unique_ptr<sim::Executor> executor =
            options.make_executor
                ? options.make_executor(table, sim_options)
                : std::make_unique<sim::KinematicExecutor>(table.scene, sim_options);
        std::vector<scene::Scene> observed;
        ClearingCallbacks callbacks;
        if (options.record) {
          callbacks.before_step = [&observed](const scene::Scene& scene,
                                              const predicates::SymbolicState&, const ScenePlan&,
                                              int) { observed.push_back(scene); };
        }
        const ClearingResult result = run_clearing(*executor, options.clearing, callbacks);
        std::vector<std::string> ids;
        for (const scene::SceneObject& o : table.scene.objects) ids.push_back(o.id);
        runs[i] = summarize_run(result, ids);
        // Planned on what a camera saw (perceived ids): count what is really left, by the
        // world's ids (the loop already reports a table the world still holds objects on as
        // not cleared).
        if (const std::optional<scene::Scene> world = executor->hidden_world()) {
          int left = 0;
          for (const std::string& id : ids) left += scene::find_object(*world, id) >= 0 ? 1 : 0;
          runs[i].objects = static_cast<int>(ids.size());
          runs[i].removed = runs[i].objects - left;
        }
        runs[i].wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                       table_start)
                             .count();
        if (options.record) options.record(BenchTrace{table, index, observed, result});
        runs[i].index = index;
        runs[i].seed = table.seed;
        runs[i].file = table.file;
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      try {
        if (options.progress) options.progress(done, static_cast<int>(n));
      } catch (...) {  // progress is only shown: its failure must not end the run
      }
    }
  };
  const std::size_t jobs = std::clamp<std::size_t>(options.jobs < 1 ? 1 : options.jobs, 1,
                                                   std::max<std::size_t>(n, 1));
  std::vector<std::thread> workers;
  for (std::size_t j = 1; j < jobs; ++j) {
    try {
      workers.emplace_back(work);
    } catch (const std::system_error&) {  // no more threads: the ones started do the work
      break;
    }
  }
  work();
  for (std::thread& w : workers) w.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return aggregate(std::move(runs));
}

}  // namespace tabula::clearing
