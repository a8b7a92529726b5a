#include "tabula/common/data_path.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace tabula::common {

std::filesystem::path data_file(std::string_view relative) {
  std::vector<std::filesystem::path> roots;
  if (const char* env = std::getenv("TABULA_DATA_DIR"); env != nullptr && *env != '\0') {
    roots.emplace_back(env);
  }
  roots.emplace_back(TABULA_SOURCE_DATA_DIR);
  roots.emplace_back(TABULA_INSTALL_DATA_DIR);
  std::string searched;
  for (const std::filesystem::path& root : roots) {
    const std::filesystem::path candidate = root / std::string(relative);
    if (std::filesystem::exists(candidate)) return candidate;
    searched += (searched.empty() ? "" : ", ") + root.string();
  }
  throw std::runtime_error("data file " + std::string(relative) + " not found (searched " +
                           searched + "; set TABULA_DATA_DIR)");
}

}  // namespace tabula::common
