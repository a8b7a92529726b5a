// The JSON of `tabula bench clear --json` (format tabula-bench/1), shared by `bench clear` and
// `bench merge`: a merge rebuilds every table's run from its JSON (bench_run_from_json: each run
// carries every decision time, so that the pooled p95 is the same) and writes the whole document
// again with bench_document, so that merging the shards of a run gives that run's JSON.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "tabula/clearing/bench.hpp"

namespace tabula::cli {

inline constexpr const char* kBenchFormat = "tabula-bench/1";

/// One table's entry of `runs`.
nlohmann::json bench_run_json(const clearing::BenchRun& run);

/// The run an entry of `runs` describes (decision summary recomputed from decision_ms.all).
/// Throws std::runtime_error "WHERE: FIELD: problem" for a missing or mistyped field.
clearing::BenchRun bench_run_from_json(const nlohmann::json& j, const std::string& where);

/// The whole document: format, command, `source` and `options` as given, the totals of `stats`,
/// wall_s and the runs.
nlohmann::json bench_document(const nlohmann::json& source, const nlohmann::json& options,
                              const clearing::BenchStatistics& stats, double wall_s);

/// `tabula bench merge PARTS...` on the `bench` command.
void register_bench_merge_command(CLI::App& bench, SelectedCommand& selected);

}  // namespace tabula::cli
