// Planner benchmarks: end to end (read + parse, ground, search) on the table-clearing problems
// and the IPC problems bundled under tests/data/pddl. Counters per problem: the time of each
// phase (ms, from the last iteration), expansions, and the plan cost. The parse/ cases read PDDL
// text only (the grounded 20-object domain, written here from the bundled lifted problem) and
// report the throughput (bytes_per_second, shown as MB/s or similar).
//
//   build/bin/tabula_bench_planner                      all
//   build/bin/tabula_bench_planner --benchmark_filter=table/n30
//   build/bin/tabula_bench_planner --benchmark_filter=parse/
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tabula/pddl/instantiate.hpp"
#include "tabula/pddl/parser.hpp"
#include "tabula/pddl/writer.hpp"
#include "tabula/planner/planner.hpp"

namespace {

using tabula::planner::PlannerOptions;
using tabula::planner::PlannerResult;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void solve_files(benchmark::State& state, const std::string& domain_path,
                 const std::string& problem_path, const std::string& heuristic, bool pruning) {
  const std::string domain_text = read(domain_path);
  const std::string problem_text = read(problem_path);
  PlannerOptions options;
  options.heuristic = heuristic;
  options.safe_pruning = pruning;
  PlannerResult result;
  double parse_ms = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const auto domain = tabula::pddl::parse_domain(domain_text, domain_path);
    const auto problem = tabula::pddl::parse_problem(problem_text, domain, problem_path);
    parse_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                   .count();
    result = tabula::planner::plan(domain, problem, options);
    benchmark::DoNotOptimize(result.cost);
  }
  state.counters["parse_ms"] = parse_ms;
  state.counters["ground_ms"] = result.timings.ground_ms;
  state.counters["search_ms"] = result.timings.search_ms;
  state.counters["expanded"] = static_cast<double>(result.statistics.expanded);
  state.counters["cost"] = static_cast<double>(result.cost);
  if (result.status != tabula::planner::SearchStatus::Solved) state.SkipWithError("not solved");
}

/// Parsing the grounded twin of a table-clearing problem (`tabula plan --pddl-out --grounded`
/// writes the same form): the domain holds one action per object and direction, ~0.8 MB at 20
/// objects. The text is written once, then parsed per iteration.
void parse_grounded(benchmark::State& state, const std::string& domain_path,
                    const std::string& problem_path) {
  const auto lifted_domain = tabula::pddl::read_domain_file(domain_path);
  const auto lifted_problem = tabula::pddl::read_problem_file(problem_path, lifted_domain);
  const tabula::pddl::GroundedPddl grounded =
      tabula::pddl::ground_to_parameterless(lifted_domain, lifted_problem);
  const std::string domain_text = tabula::pddl::write_domain(grounded.domain);
  const std::string problem_text = tabula::pddl::write_problem(grounded.problem);
  for (auto _ : state) {
    const auto domain = tabula::pddl::parse_domain(domain_text, "domain.pddl");
    const auto problem = tabula::pddl::parse_problem(problem_text, domain, "problem.pddl");
    benchmark::DoNotOptimize(problem.init.size());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(domain_text.size() + problem_text.size()));
  state.counters["bytes"] = static_cast<double>(domain_text.size() + problem_text.size());
}

void register_all() {
  const std::string data = TABULA_TEST_DATA_DIR "/pddl/";
  const std::string tc = data + "table-clearing/";
  for (const char* n : {"n7", "n20"}) {
    benchmark::RegisterBenchmark((std::string("parse/table/") + n + "-s1/grounded").c_str(),
                                 parse_grounded, tc + "lifted/domain.pddl",
                                 tc + "lifted/" + n + "-s1.pddl")
        ->Unit(benchmark::kMillisecond);
  }
  for (const char* n : {"n5", "n7", "n10", "n15", "n20", "n30"}) {
    for (const char* s : {"s1", "s2"}) {
      const std::string name = std::string(n) + "-" + s;
      benchmark::RegisterBenchmark(("table/" + name + "/lifted").c_str(), solve_files,
                                   tc + "lifted/domain.pddl", tc + "lifted/" + name + ".pddl",
                                   "lmcut", true)
          ->Unit(benchmark::kMillisecond);
      if (std::string(n) == "n5" || std::string(n) == "n7" || std::string(n) == "n10") {
        benchmark::RegisterBenchmark(("table/" + name + "/grounded").c_str(), solve_files,
                                     tc + "grounded/" + name + "-domain.pddl",
                                     tc + "grounded/" + name + ".pddl", "lmcut", true)
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("table/" + name + "/lifted-nopruning").c_str(), solve_files,
                                     tc + "lifted/domain.pddl", tc + "lifted/" + name + ".pddl",
                                     "lmcut", false)
            ->Unit(benchmark::kMillisecond);
      }
    }
  }
  struct Ipc {
    const char* domain;
    const char* problem;
  };
  for (const Ipc& p : {Ipc{"gripper", "prob04"}, Ipc{"blocks", "probBLOCKS-7-0"},
                       Ipc{"miconic", "s5-0"}, Ipc{"elevators-opt08-strips", "p03"},
                       Ipc{"miconic-simpleadl", "s4-0"}}) {
    const std::string dir = data + p.domain + "/";
    const std::string h = std::string(p.domain) == "miconic-simpleadl" ? "hmax" : "lmcut";
    benchmark::RegisterBenchmark((std::string("ipc/") + p.domain + "/" + p.problem).c_str(),
                                 solve_files, dir + "domain.pddl",
                                 dir + p.problem + ".pddl", h, true)
        ->Unit(benchmark::kMillisecond);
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
