// shared.h — ../shared as the tests see it, and the skip every test that needs it takes.
//
//   TEST(Golden, S1) {
//     SDS_REQUIRE_SHARED("sds-software/golden/S1-compile-fiiexample/simh.sim");
//     auto script = sds::test::shared_path("sds-software/golden/S1-compile-fiiexample/simh.sim");
//     ...
//   }
//
// The folder is $SDS920_SHARED when set (the app's variable, so a test and the sds920 it
// runs agree), else ../shared beside the source tree as CMake found it (SDS_SHARED_DIR).
// A user's clone has no ../shared: every test that needs it reports itself skipped,
// naming the missing file. CTest counts such a test as skipped (SKIP_REGULAR_EXPRESSION
// in tests/CMakeLists.txt); .ci/run fails when any test skipped where ../shared exists,
// and the CTest `user_clone` runs the suite with SDS920_SHARED pointing nowhere.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace sds::test {

inline std::filesystem::path shared_dir() {
  if (const char* e = std::getenv("SDS920_SHARED"); e && *e) return e;
  return SDS_SHARED_DIR;
}

inline std::string shared_path(const std::string& rel) { return (shared_dir() / rel).string(); }

// Why a test cannot run: the first of the files under ../shared it needs that is absent,
// or "" when all are there.
inline std::string shared_missing(std::initializer_list<const char*> rels) {
  for (const char* r : rels)
    if (!std::filesystem::exists(shared_dir() / r))
      return shared_path(r) + " is absent (../shared, the original SDS software, is not beside the checkout; "
                              "set SDS920_SHARED to its folder)";
  return "";
}

}  // namespace sds::test

// Skips the calling test unless every named file exists under ../shared.
#define SDS_REQUIRE_SHARED(...)                                                          \
  do {                                                                                   \
    if (const std::string why_ = ::sds::test::shared_missing({__VA_ARGS__}); !why_.empty()) \
      GTEST_SKIP() << why_;                                                              \
  } while (0)
