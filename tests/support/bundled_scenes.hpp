// Test support: the scene files bundled in data/scenes/.
#pragma once

#include <filesystem>
#include <string>

namespace tabula::test {

/// data/scenes/<name> of the source tree, e.g. "paper_fig1.json" or "original/test3.json".
inline std::string bundled_scene_path(const std::string& name) {
  return (std::filesystem::path(TABULA_TEST_DATA_DIR) / ".." / ".." / "data" / "scenes" / name)
      .string();
}

}  // namespace tabula::test
