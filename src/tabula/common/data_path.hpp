// tabula::common — finding the files tabula reads at run time (domain PDDL, robots, scenes).
//
// A relative name such as "pddl/table-clearing.pddl" is looked up, in order, in
//   1. $TABULA_DATA_DIR, if set;
//   2. the source tree's data/ (for a build tree: compiled in);
//   3. the installed share/tabula/ (compiled in from CMAKE_INSTALL_PREFIX).
// The first that exists wins; none → std::runtime_error naming the places searched.
#pragma once

#include <filesystem>
#include <string_view>

namespace tabula::common {

std::filesystem::path data_file(std::string_view relative);

}  // namespace tabula::common
