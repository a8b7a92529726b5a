// tabula::common — small pieces of text that every message writer needs the same way: a token
// cut for quoting, and a number for people.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace tabula::common {

/// The most bytes of a token (a name, an id, a value) an error message quotes: a 5 MB name in a
/// file must not become a 5 MB message.
inline constexpr std::size_t kMaxQuotedBytes = 40;

/// `text`, or its first kMaxQuotedBytes bytes (never splitting a UTF-8 character) then "…".
inline std::string cut_token(std::string_view text, std::size_t max_bytes = kMaxQuotedBytes) {
  if (text.size() <= max_bytes) return std::string(text);
  constexpr unsigned char kContinuationMask = 0xC0;  // 10xxxxxx continues a character
  constexpr unsigned char kContinuationBits = 0x80;
  std::size_t cut = max_bytes;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & kContinuationMask) == kContinuationBits) {
    --cut;
  }
  return std::string(text.substr(0, cut)) + "\u2026";
}

/// A number as people read it in a message: 6 significant digits, "1e+06" style beyond that
/// (never DBL_MAX's 309 digits).
inline std::string readable(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace tabula::common
