// Closed-loop benchmarks: `tabula clear` on the paper's 7-object demo (WAM and Panda) and on
// generated 20-object scenes, with the kinematic executor, without and with push noise. The
// generated clutter spreads to 1.07 m from the WAM's base at x = 0.10, beyond its reach, so the
// `/base0.3` variants put the base at the table's near edge (x = 0.30), where the arm reaches
// nearly everything.
// One iteration is the whole loop; counters (from the last iteration):
//   decisions, decision_ms (mean per decision: predicates + planning + IK), median_decision_ms,
//   first_decision_ms,
//   max_decision_ms, predicates_ms / planning_ms / ik_ms (means per decision),
//   ik_lazy / ik_eager (actions checked per decision: lazy vs an eager check of every action),
//   cleared (1/0), left (objects left).
//
//   build/bin/tabula_bench_clear
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tabula/clearing/clearing_loop.hpp"
#include "tabula/common/data_path.hpp"
#include "tabula/scene/generate.hpp"
#include "tabula/scene/scene_io.hpp"
#include "tabula/sim/kinematic_executor.hpp"

namespace {

using tabula::clearing::ClearingResult;
using tabula::clearing::StepRecord;

constexpr double kNearBaseX = 0.30;  // m: the WAM's base over the table's near edge

void clear_scene(benchmark::State& state, const tabula::scene::Scene& scene, double noise) {
  ClearingResult result;
  for (auto _ : state) {
    tabula::sim::KinematicOptions sim;
    sim.push_noise = noise;
    sim.seed = 1;
    tabula::sim::KinematicExecutor executor(scene, sim);
    result = tabula::clearing::run_clearing(executor, {});
    benchmark::DoNotOptimize(result.executed_cost);
  }
  const double n = std::max<double>(1, static_cast<double>(result.steps.size()));
  double decision = 0, predicates = 0, planning = 0, ik = 0, worst = 0;
  std::vector<double> decisions;
  for (const StepRecord& s : result.steps) {
    decisions.push_back(s.decision_ms);
    decision += s.decision_ms;
    predicates += s.predicates_ms;
    planning += s.planning_ms;
    ik += s.ik_ms;
    worst = std::max(worst, s.decision_ms);
  }
  state.counters["decisions"] = static_cast<double>(result.steps.size());
  state.counters["decision_ms"] = decision / n;
  std::sort(decisions.begin(), decisions.end());
  state.counters["median_decision_ms"] = decisions.empty() ? 0 : decisions[decisions.size() / 2];
  state.counters["first_decision_ms"] = result.steps.empty() ? 0 : result.steps[0].decision_ms;
  state.counters["max_decision_ms"] = worst;
  state.counters["predicates_ms"] = predicates / n;
  state.counters["planning_ms"] = planning / n;
  state.counters["ik_ms"] = ik / n;
  state.counters["ik_lazy"] = static_cast<double>(result.ik_checks) / n;
  state.counters["ik_eager"] = static_cast<double>(result.eager_checks) / n;
  state.counters["cleared"] = result.status == tabula::clearing::ClearingStatus::Cleared ? 1 : 0;
  state.counters["left"] = static_cast<double>(result.left.size());
}

void register_all() {
  static const tabula::scene::Scene fig1 =
      tabula::scene::read_scene_file(tabula::common::data_file("scenes/paper_fig1.json"));
  static const tabula::scene::Scene fig1_panda =
      tabula::scene::read_scene_file(tabula::common::data_file("scenes/paper_fig1_panda.json"));
  for (const double noise : {0.0, 0.1}) {
    const std::string suffix = noise > 0 ? "/noise0.1" : "";
    benchmark::RegisterBenchmark(("clear/paper_fig1" + suffix).c_str(), clear_scene, fig1, noise)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("clear/paper_fig1_panda" + suffix).c_str(), clear_scene,
                                 fig1_panda, noise)
        ->Unit(benchmark::kMillisecond);
    for (std::uint64_t seed : {1, 2, 3}) {
      tabula::scene::GenerateOptions options;
      options.objects = 20;
      options.seed = seed;
      tabula::scene::Scene scene = tabula::scene::generate_scene(options);
      const std::string name = "clear/generated/n20-s" + std::to_string(seed);
      benchmark::RegisterBenchmark((name + suffix).c_str(), clear_scene, scene, noise)
          ->Unit(benchmark::kMillisecond);
      scene.robot.X_WB.translation().x() = kNearBaseX;
      benchmark::RegisterBenchmark((name + "/base0.3" + suffix).c_str(), clear_scene, scene, noise)
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
