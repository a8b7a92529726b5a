// The CLI's JSON output as text.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace tabula::cli {

/// JSON text, indented by 2. Strings that are not valid UTF-8 (a scene path or an id with
/// Latin-1 bytes, say) have their bad bytes replaced by U+FFFD instead of failing the dump.
inline std::string json_text(const nlohmann::json& j) {
  constexpr int kIndent = 2;
  return j.dump(kIndent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace tabula::cli
