// original_test.cpp — the surviving 1965 system on the emulated 920
// (tests/fortran/original_harness.h): frun.bo (RT63) repaired as it loads and
// flib_corrected, loaded by the original loader and driven routine by routine, as our
// run-time is (runtime_harness.h). Skipped, with the reason, where ../shared/sds-software
// is absent.
//
//   FLM of two operands with low fraction bits: as keyed, frun.bo's FLM is off by up to
//   ~2e5 units of the last bit; repaired, it is the product to about one unit.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/fortran/original_harness.h"

namespace sds::fortran {
namespace {

using test::OriginalSystem;

Real39 make(std::int64_t f, int e) {
  const std::uint64_t u = static_cast<std::uint64_t>(f) & ((std::uint64_t{1} << 39) - 1);
  return Real39::from_words(static_cast<Word>(((u & 077777) << 9) | (static_cast<unsigned>(e) & 0777)),
                            static_cast<Word>(u >> 15));
}

// The repairs are needed, and the harness really runs frun.bo's code: as keyed, FLM of
// two random operands is far off (the low halves enter MUL signed and 4x too large).
TEST(Original, TheDeckAsKeyedNeedsTheRepairs) {
  std::string why;
  auto repaired = OriginalSystem::open(why);
  if (!repaired) GTEST_SKIP() << "the 1965 system could not be loaded: " << why;
  auto keyed = OriginalSystem::open(why, false);
  ASSERT_TRUE(keyed) << why;
  const Real39 x = make((std::int64_t{5} << 35) + 0123456, 3), y = make(-(std::int64_t{6} << 35) - 0765432, -2);
  const long double exact = x.to_long_double() * y.to_long_double();
  const long double unit = std::ldexp(1.0L, -38 + 1);  // |x*y| in [0.5, 1) * 2^1
  EXPECT_LT(std::fabs(repaired->pop("FLM", x, y).value.to_long_double() - exact), 2 * unit);
  EXPECT_GT(std::fabs(keyed->pop("FLM", x, y).value.to_long_double() - exact), 100 * unit);
  // The library is there, by the loader's map, and works through the 1963 FFA.
  EXPECT_NEAR(static_cast<double>(repaired->call("SQRT", {test::PopDriver::real(Real39(2.0))}).value), std::sqrt(2.0),
              1e-11);
}

}  // namespace
}  // namespace sds::fortran
