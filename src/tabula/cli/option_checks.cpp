#include "option_checks.hpp"

#include "tabula/common/text.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <system_error>

namespace tabula::cli {

namespace {

/// The value as given, cut for the message (a value can be any length).
std::string quoted_value(const std::string& value) { return "'" + common::cut_token(value) + "'"; }

bool parse_finite(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE && std::isfinite(value);
}

CLI::Validator finite_check(double low, bool low_open, double high, const std::string& unit,
                            const std::string& range) {
  const std::string expected = "expected a number in " + range + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0;
        if (!parse_finite(text, value)) return expected + ", got " + quoted_value(text);
        const bool above_low = low_open ? value > low : value >= low;
        if (!above_low || value > high) return expected + ", got " + readable(value);
        return std::string();
      },
      "NUMBER in " + range);
}

}  // namespace

CLI::Validator finite_in(double low, double high, const std::string& unit) {
  return finite_check(low, false, high, unit, "[" + readable(low) + ", " + readable(high) + "]");
}

CLI::Validator finite_positive(double high, const std::string& unit) {
  return finite_check(0, true, high, unit, "(0, " + readable(high) + "]");
}

CLI::Validator integer_in(std::uint64_t low, std::uint64_t high) {
  const std::string range = "[" + std::to_string(low) + ", " + std::to_string(high) + "]";
  const std::string expected = "expected an integer in " + range;
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const char* first = text.c_str();
        const char* last = first + text.size();
        if (first != last && *first == '+') ++first;
        const bool digits_only =
            first != last && std::all_of(first, last, [](char c) { return c >= '0' && c <= '9'; });
        std::uint64_t value = 0;
        if (!digits_only || std::from_chars(first, last, value).ec != std::errc()) {
          return expected + ", got " + quoted_value(text);
        }
        if (value < low || value > high) return expected + ", got " + std::to_string(value);
        return std::string();
      },
      "INTEGER in " + range);
}

}  // namespace tabula::cli
