// tabula-full — every command of tabula (cli/full_command_line.cpp), with the geometry
// libraries. People run `tabula` (main.cpp), which starts this program for every command but
// `solve`; it is installed beside it, in libexec.
#include "commands.hpp"

int main(int argc, char** argv) { return tabula::cli::run_command_line(argc, argv); }
