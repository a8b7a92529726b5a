// tabula CLI: each subcommand registers itself on the application. Parsing only records which
// command was chosen, with its checked arguments (`SelectedCommand`); running it is a second
// step, so the command line can be parsed (and fuzzed) without running anything.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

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

/// The whole command line: the application's description, --version and every subcommand.
void build_command_line(CLI::App& app, SelectedCommand& selected);

/// The names of the subcommands, in the order --help lists them.
const std::vector<std::string>& command_names();

/// What `main` does: parse (exit 30 on a bad command line), run the chosen command, map any
/// exception that leaves it to its exit code (errors.hpp), and check that stdout was written.
int run_command_line(int argc, const char* const* argv);

}  // namespace tabula::cli
