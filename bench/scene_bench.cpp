// Scene benchmarks: geometric predicates and planning on the paper's 7-object demo and on
// generated scenes of 10, 20 and 50 objects. Counters (from the last iteration): predicates_ms,
// planning_ms, cost, facts (block relations), solved (1/0).
//
// And the facts after one action, as the closed loop needs them: update_predicates from the facts
// before, against compute_predicates from scratch, over every grasp of an unblocked object with
// nothing on it (the object is removed) or every unblocked push (the object moved by its length),
// one successor per iteration in turn. Counters: mean pushes_recomputed, clearances_recomputed
// and grasps_recomputed per update (0 for the full computation), successors.
//
//   build/bin/tabula_bench_scene
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <vector>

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

// The scenes after each action of one kind (see the file comment).
enum class Action { Grasp, Push };

std::vector<tabula::scene::Scene> successors(const tabula::scene::Scene& scene,
                                             const tabula::predicates::SymbolicState& state,
                                             Action action) {
  std::vector<tabula::scene::Scene> out;
  const int n = static_cast<int>(scene.objects.size());
  std::vector<char> loaded(n, 0);
  for (const auto& [a, b] : state.on) loaded[b] = 1;
  for (int o = 0; o < n; ++o) {
    if (action == Action::Grasp) {
      const auto& grasp = state.grasps[o];
      if (!grasp.graspable || !grasp.blockers.empty() || loaded[o]) continue;
      out.push_back(scene);
      out.back().objects.erase(out.back().objects.begin() + o);
      continue;
    }
    for (const auto& push : state.pushes[o]) {
      if (!push.offered || !push.blockers.empty() || loaded[o]) continue;
      out.push_back(scene);
      out.back().objects[o].X_WO.translation() += push.length * push.direction_W;
    }
  }
  return out;
}

void facts_after_action(benchmark::State& state, const tabula::scene::Scene& scene, Action action,
                        bool update) {
  const tabula::predicates::SymbolicState before = tabula::predicates::compute_predicates(scene);
  const std::vector<tabula::scene::Scene> after = successors(scene, before, action);
  if (after.empty()) {
    state.SkipWithError("no such action");
    return;
  }
  std::size_t next = 0;
  double pushes = 0, clearances = 0, grasps = 0, updates = 0;
  for (auto _ : state) {
    const tabula::scene::Scene& successor = after[next];
    next = (next + 1) % after.size();
    tabula::predicates::UpdateStatistics statistics;
    const tabula::predicates::SymbolicState facts =
        update ? tabula::predicates::update_predicates(successor, scene, before, &statistics)
               : tabula::predicates::compute_predicates(successor);
    benchmark::DoNotOptimize(facts.pushes.data());
    pushes += statistics.pushes_recomputed;
    clearances += statistics.clearances_recomputed;
    grasps += statistics.grasps_recomputed;
    updates += 1;
  }
  state.counters["pushes_recomputed"] = pushes / updates;
  state.counters["clearances_recomputed"] = clearances / updates;
  state.counters["grasps_recomputed"] = grasps / updates;
  state.counters["successors"] = static_cast<double>(after.size());
}

void register_updates(const std::string& name, const tabula::scene::Scene& scene) {
  for (const Action action : {Action::Grasp, Action::Push}) {
    const std::string after = action == Action::Grasp ? "/after-grasp" : "/after-push";
    for (const bool update : {true, false}) {
      benchmark::RegisterBenchmark(
          ((update ? "update/" : "compute/") + name + after).c_str(),
          [=](benchmark::State& state) { facts_after_action(state, scene, action, update); })
          ->Unit(benchmark::kMillisecond);
    }
  }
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
  register_updates("paper_fig1", fig1);
  for (std::uint64_t seed : {1, 2}) {
    tabula::scene::GenerateOptions options;
    options.objects = 20;
    options.seed = seed;
    register_updates("generated/n20-s" + std::to_string(seed),
                     tabula::scene::generate_scene(options));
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
