// float39_constants.inc — the decimal conversions' REAL constants (low word, high word),
// exact (truncated towards zero) from 80-digit values; fortran/runtime/conv.s holds the
// same words.
// Included inside an anonymous namespace of float39.cpp only.
constexpr Real39 kTen1 = Real39::from_words(000000004, 024000000);  // 10^1
constexpr Real39 kTen2 = Real39::from_words(000000007, 031000000);  // 10^2
constexpr Real39 kTen4 = Real39::from_words(000000016, 023420000);  // 10^4
constexpr Real39 kTen8 = Real39::from_words(000000033, 027657020);  // 10^8
constexpr Real39 kTen16 = Real39::from_words(067701066, 021606744);  // 10^16
constexpr Real39 kTen32 = Real39::from_words(065012153, 023561326);  // 10^32
constexpr Real39 kTen64 = Real39::from_words(051177325, 030236017);  // 10^64
constexpr Real39 kHalf = Real39::from_words(000000000, 020000000);
constexpr Real39 kOne = Real39::from_words(000000001, 020000000);
constexpr Real39 kTen = Real39::from_words(000000004, 024000000);
