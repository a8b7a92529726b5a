// tabula CLI: each subcommand registers itself on the application. Parsing only records which
// command was chosen, with its checked arguments (`SelectedCommand`); running it is a second
// step, so the command line can be parsed (and fuzzed) without running anything.
//
// Two programs (README, "Start-up"): the core `tabula` (core_command_line.cpp) links only the
// planner and runs `solve` itself; for anything else it runs the full program (`tabula-full`,
// full_command_line.cpp: every command, the geometry libraries) with the same arguments.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "error_mapping.hpp"

namespace tabula::cli {

/// The subcommand the command line chose: its name and how to run it (returns the exit code).
struct SelectedCommand {
  std::string name;
  std::function<int()> run;
};

/// `tabula solve DOMAIN PROBLEM ...`: the built-in PDDL planner.
void register_solve_command(CLI::App& app, SelectedCommand& selected);

/// `tabula plan SCENE ...`: facts and the cheapest push/grasp plan of a scene.
void register_plan_command(CLI::App& app, SelectedCommand& selected);

/// `tabula clear SCENE ...`: the closed loop (plan, check reachability, execute, replan).
void register_clear_command(CLI::App& app, SelectedCommand& selected);

/// `tabula generate ...`: random cluttered scenes.
void register_generate_command(CLI::App& app, SelectedCommand& selected);

/// `tabula bench clear ...`: clear many tables (generated or scene files) and aggregate.
void register_bench_command(CLI::App& app, SelectedCommand& selected);
/// `tabula bench perception ...` (bench_perception_command.cpp), a subcommand of `bench`.
void register_bench_perception_command(CLI::App& bench, SelectedCommand& selected);
/// `tabula render SCENE -o cloud.pcd`: the virtual depth camera (perception stage).
void register_render_command(CLI::App& app, SelectedCommand& selected);

/// `tabula perceive CLOUD`: the perceived scene of a point cloud (perception stage).
void register_perceive_command(CLI::App& app, SelectedCommand& selected);

/// What both programs' command lines share: the application's description, --version, and
/// exactly one command.
void describe_application(CLI::App& app);

/// The whole command line (the full program's): describe_application and every subcommand.
void build_command_line(CLI::App& app, SelectedCommand& selected);

/// The names of the subcommands, in the order --help lists them.
const std::vector<std::string>& command_names();

/// Runs the chosen command, maps an exception that leaves it to its exit code (by
/// `stage_errors` first, then error_mapping.hpp) and checks that stdout was written.
int run_selected_command(const SelectedCommand& selected, StageErrors stage_errors);

/// What the full program's `main` does: parse (exit 30 on a bad command line), run the chosen
/// command, map any exception that leaves it to its exit code (errors.hpp), and check that
/// stdout was written.
int run_command_line(int argc, const char* const* argv);

/// The full program: TABULA_FULL_PROGRAM (set by CMake, `../libexec/tabula/tabula-full` by
/// default) relative to the directory of the running program (/proc/self/exe), in the build tree
/// as when installed. Empty when the running program's path cannot be read.
std::filesystem::path full_program_path();

/// Replaces this process by the full program, with the same arguments (`argv`, ending in
/// nullptr). Returns only when that fails, after "tabula: cannot run PATH: REASON" on stderr:
/// exit code 35 (an incomplete installation).
int run_full_program(char** argv);

/// What the core program's `main` does: `tabula solve ...` is parsed and run as the full
/// program would (same help, messages and exit codes); anything else (another command, --help,
/// --version, no command, a bad command line) is run by the full program (run_full_program).
int run_core_command_line(int argc, char** argv);

}  // namespace tabula::cli
