// tabula CLI: each subcommand registers itself on the application and returns its exit code
// through the shared `exit_code`.
#pragma once

#include <CLI/CLI.hpp>

namespace tabula::cli {

/// `tabula solve DOMAIN PROBLEM ...`: the built-in PDDL planner.
void register_solve_command(CLI::App& app, int& exit_code);

/// `tabula plan SCENE ...`: facts and the cheapest push/grasp plan of a scene.
void register_plan_command(CLI::App& app, int& exit_code);

/// `tabula clear SCENE ...`: the closed loop (plan, check reachability, execute, replan).
void register_clear_command(CLI::App& app, int& exit_code);

/// `tabula generate ...`: random cluttered scenes.
void register_generate_command(CLI::App& app, int& exit_code);

}  // namespace tabula::cli
