// tabula::common — decoding UTF-8 for the writers that escape text (SVG/XML, the ids in PDDL
// comments): one decoder, so that every output treats a bad byte the same way.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace tabula::common {

/// What an invalid byte decodes to.
inline constexpr char32_t kInvalidCodePoint = 0xFFFFFFFF;
/// U+FFFD REPLACEMENT CHARACTER, what the writers put in place of what they cannot write.
inline constexpr std::string_view kReplacementCharacter = "\xEF\xBF\xBD";

/// Calls visit(code_point, bytes) for each UTF-8 sequence of text, in order; `bytes` is the
/// sequence itself. A byte that does not start a valid sequence (a stray continuation byte, a
/// truncated or overlong sequence, a surrogate, beyond U+10FFFF) is visited alone, with
/// kInvalidCodePoint.
template <class Visit>
void for_each_code_point(std::string_view text, Visit&& visit) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    std::size_t length = 0;
    char32_t cp = 0, least = 0;
    if (lead < 0x80) {
      length = 1, cp = lead;
    } else if (lead >= 0xC2 && lead < 0xE0) {
      length = 2, cp = lead & 0x1Fu, least = 0x80;
    } else if (lead >= 0xE0 && lead < 0xF0) {
      length = 3, cp = lead & 0x0Fu, least = 0x800;
    } else if (lead >= 0xF0 && lead < 0xF5) {
      length = 4, cp = lead & 0x07u, least = 0x10000;
    }
    bool valid = length != 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      valid = (byte(i + k) & 0xC0u) == 0x80u;
      cp = (cp << 6) | (byte(i + k) & 0x3Fu);
    }
    valid = valid && cp >= least && cp <= 0x10FFFF && !(cp >= 0xD800 && cp <= 0xDFFF);
    if (!valid) length = 1, cp = kInvalidCodePoint;
    visit(cp, text.substr(i, length));
    i += length;
  }
}

}  // namespace tabula::common
