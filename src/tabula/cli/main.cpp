// tabula — plans and executes the clearing of a cluttered table by a robot arm that pushes and
// grasps. This is the core program (cli/core_command_line.cpp): it runs `tabula solve` with only
// the planner linked, and hands every other command to the full program (full_main.cpp); every
// stage is also a library (see the README).
#include "commands.hpp"

int main(int argc, char** argv) { return tabula::cli::run_core_command_line(argc, argv); }
