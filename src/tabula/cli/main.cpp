// tabula — plans and executes the clearing of a cluttered table by a robot arm that pushes and
// grasps. This is the command line (cli/command_line.cpp); every stage is also a library (see
// the README).
#include "commands.hpp"

int main(int argc, char** argv) { return tabula::cli::run_command_line(argc, argv); }
