// Writing output files all-or-nothing: the text goes to a temporary file beside the target,
// which is renamed over the target only when complete.
#pragma once

#include <filesystem>
#include <string>

namespace tabula::cli {

/// Throws std::runtime_error("FILE: cannot write: REASON") on failure; leaves no partial file.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace tabula::cli
