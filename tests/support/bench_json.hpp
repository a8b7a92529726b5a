// Test support: a `bench clear --json` document without its time fields (decision_ms, wall_s),
// the only fields that differ from run to run of the same tables.
#pragma once

#include <nlohmann/json.hpp>

namespace tabula::test {

inline nlohmann::json without_times(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("decision_ms");
    j.erase("wall_s");
    for (auto& [key, value] : j.items()) value = without_times(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = without_times(value);
  }
  return j;
}

}  // namespace tabula::test
