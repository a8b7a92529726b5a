// Test support: whether the tests run in the sanitizer build (scripts/test.sh's ASan + UBSan
// build, CMake option TABULA_SANITIZE). Random cross-checks run fewer cases there: they run 10–50×
// slower under the sanitizers, and the release build runs every case.
#pragma once

namespace tabula::test {

#ifdef TABULA_SANITIZED_BUILD
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

/// `release` cases in the release build, `sanitized` in the sanitizer build.
constexpr int cases(int release, int sanitized) { return kSanitizedBuild ? sanitized : release; }

}  // namespace tabula::test
