// Scene benchmarks: geometric predicates and planning on the paper's 7-object demo and on
// generated scenes of 10, 20 and 50 objects. Counters (from the last iteration): predicates_ms,
// planning_ms, cost, facts (block relations), solved (1/0).
//
//   build/bin/tabula_bench_scene
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "tabula/clearing/scene_planner.hpp"
#include "tabula/common/data_path.hpp"
#include "tabula/predicates/predicates.hpp"
#include "tabula/scene/generate.hpp"
#include "tabula/scene/scene_io.hpp"

namespace {

void plan_scene_end_to_end(benchmark::State& state, const tabula::scene::Scene& scene) {
  double predicates_ms = 0;
  tabula::clearing::ScenePlan plan;
  std::size_t facts = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const tabula::predicates::SymbolicState s = tabula::predicates::compute_predicates(scene);
    predicates_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    plan = tabula::clearing::plan_scene(s, tabula::clearing::ScenePlanOptions{});
    facts = s.on.size();
    for (const auto& g : s.grasps) facts += g.blockers.size();
    for (const auto& pushes : s.pushes) {
      for (const auto& p : pushes) facts += p.blockers.size();
    }
    benchmark::DoNotOptimize(plan.cost);
  }
  state.counters["predicates_ms"] = predicates_ms;
  state.counters["planning_ms"] = plan.planning_ms;
  state.counters["cost"] = static_cast<double>(plan.cost);
  state.counters["facts"] = static_cast<double>(facts);
  state.counters["solved"] = plan.status == tabula::planner::SearchStatus::Solved ? 1 : 0;
}

void register_all() {
  static const tabula::scene::Scene fig1 =
      tabula::scene::read_scene_file(tabula::common::data_file("scenes/paper_fig1.json"));
  benchmark::RegisterBenchmark("scene/paper_fig1", plan_scene_end_to_end, fig1)
      ->Unit(benchmark::kMillisecond);
  for (int n : {10, 20, 50}) {
    for (std::uint64_t seed : {1, 2}) {
      tabula::scene::GenerateOptions options;
      options.objects = n;
      options.seed = seed;
      benchmark::RegisterBenchmark(
          ("scene/generated/n" + std::to_string(n) + "-s" + std::to_string(seed)).c_str(),
          plan_scene_end_to_end, tabula::scene::generate_scene(options))
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
