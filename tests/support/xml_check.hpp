// Test support: a small XML well-formedness check (no DTD, no CDATA, no processing instructions:
// what tabula's SVG writer produces), for tests that must not depend on an installed xmllint.
#pragma once

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace tabula::test {

/// Empty when `text` is well-formed XML of that subset; else what is wrong and where. Checks:
/// one root element, tags nested and closed in order, attributes quoted, no raw '<' in text or
/// attribute values, every '&' starting one of the five predefined entities or a character
/// reference, no control character other than tab, newline and carriage return.
inline std::string xml_problem(const std::string& text) {
  std::vector<std::string> open;
  bool had_root = false;
  auto at = [&](std::size_t i) { return " at byte " + std::to_string(i); };
  auto name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' ||
           c == '.' || static_cast<unsigned char>(c) >= 0x80;
  };
  auto check_char_data = [&](std::size_t from, std::size_t to) -> std::string {
    for (std::size_t i = from; i < to; ++i) {
      const unsigned char c = static_cast<unsigned char>(text[i]);
      if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return "control character" + at(i);
      if (c == '<') return "raw '<'" + at(i);
      if (c == '&') {
        const std::size_t semi = text.find(';', i);
        if (semi == std::string::npos || semi > to) return "unterminated '&'" + at(i);
        const std::string entity = text.substr(i + 1, semi - i - 1);
        const bool known = entity == "amp" || entity == "lt" || entity == "gt" ||
                           entity == "quot" || entity == "apos" ||
                           (entity.size() > 1 && entity[0] == '#');
        if (!known) return "unknown entity &" + entity + ";" + at(i);
      }
    }
    return "";
  };
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] != '<') {
      const std::size_t next = std::min(text.find('<', i), text.size());
      if (open.empty() && text.find_first_not_of(" \t\r\n", i) < next) {
        return "text outside the root" + at(i);
      }
      if (const std::string problem = check_char_data(i, next); !problem.empty()) return problem;
      i = next;
      continue;
    }
    const bool closing = i + 1 < text.size() && text[i + 1] == '/';
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t name_start = j;
    while (j < text.size() && name_char(text[j])) ++j;
    const std::string name = text.substr(name_start, j - name_start);
    if (name.empty()) return "tag without a name" + at(i);
    if (closing) {
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j >= text.size() || text[j] != '>') return "bad closing tag" + at(i);
      if (open.empty() || open.back() != name) return "</" + name + "> does not match" + at(i);
      open.pop_back();
      i = j + 1;
      continue;
    }
    if (open.empty() && had_root) return "a second root element" + at(i);
    // Attributes: name="value" or name='value'.
    while (true) {
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j >= text.size()) return "unterminated tag" + at(i);
      if (text[j] == '>' || (text[j] == '/' && j + 1 < text.size() && text[j + 1] == '>')) break;
      const std::size_t attribute_start = j;
      while (j < text.size() && name_char(text[j])) ++j;
      if (j == attribute_start || j >= text.size() || text[j] != '=') {
        return "bad attribute" + at(attribute_start);
      }
      ++j;
      if (j >= text.size() || (text[j] != '"' && text[j] != '\'')) {
        return "unquoted attribute" + at(j);
      }
      const std::size_t end = text.find(text[j], j + 1);
      if (end == std::string::npos) return "unterminated attribute" + at(j);
      if (const std::string problem = check_char_data(j + 1, end); !problem.empty()) return problem;
      j = end + 1;
    }
    had_root = true;
    if (text[j] == '/') {
      i = j + 2;
    } else {
      open.push_back(name);
      i = j + 1;
    }
  }
  if (!open.empty()) return "<" + open.back() + "> not closed";
  if (!had_root) return "no root element";
  return "";
}

}  // namespace tabula::test
