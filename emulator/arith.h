// arith.h — the 920's MUL and DIV on 24-bit two's-complement fractions, bit-exact.
//
//   AB r = multiply(03, 012345670);     // r.a == 0, r.b == 076543120 (AB = 2*|A|*|M|)
//   AB q = divide(0, 0200, 07);         // 128/7 with the integer idiom: q.a == 011, q.b == 1
//
// DIV is defined by the non-restoring algorithm of sds920.md §4.5 (divide_reference);
// divide() gives the same bits with one host division when the quotient fits, and falls
// back to the reference algorithm otherwise (its overflow results are "garbage" that must
// still match SIMH bit for bit). tests/emulator/arith_test.cpp checks the two agree.
#pragma once

#include <cstdint>

#include "emulator/word.h"

namespace sds {

struct AB {
  Word a, b;
  bool overflow;
};

// MUL, sds920.md §4.4: signed magnitude; the 46-bit product as a 48-bit fraction.
constexpr AB multiply(Word a, Word m) {
  const bool neg = ((a ^ m) & kSign) != 0;
  const std::uint64_t ma = (a & kSign) ? negate(a) : a;
  const std::uint64_t mm = (m & kSign) ? negate(m) : m;
  if (ma == 0 || mm == 0) return {0, 0, false};
  constexpr std::uint64_t kMask48 = (std::uint64_t{1} << 48) - 1;
  std::uint64_t ab = (ma * mm) << 1;
  bool ov = false;
  if (neg) ab = (~ab + 1) & kMask48;
  else if (ab >> 47) ov = true;  // only (-1) x (-1)
  return {static_cast<Word>((ab >> 24) & kWordMask), static_cast<Word>(ab & kWordMask), ov};
}

// DIV, sds920.md §4.5: dividend AB, divisor M; quotient to A, remainder (with the
// dividend's sign) to B. `overflow` when the quotient does not fit.
constexpr AB divide_reference(Word a, Word b, Word m) {
  Word dh = a, dl = b;
  const Word d = (m & kSign) ? negate(m) : m;
  if (a & kSign) {  // 47-bit negate starting at B bit 22, B bit 23 unchanged
    dl = (((dl ^ kWordMask) + 2) & (kWordMask & ~Word{1})) | (dl & 1);
    dh = ((dh ^ kWordMask) + (dl <= 1 ? 1 : 0)) & kWordMask;
  }
  const bool ov = dh > d || (dh == d && dl) || (dh == d && !((a ^ m) & kSign));
  dh = (dh - d) & kWordMask;
  Word q = 0;
  for (int i = 0; i < 23; ++i) {
    q = (q << 1) | ((dh & kSign) ? 0 : 1);
    dh = ((dh << 1) | (dl >> 23)) & kWordMask;
    dl = (dl << 1) & kWordMask;
    dh = (q & 1) ? (dh - d) & kWordMask : (dh + d) & kWordMask;
  }
  q = (q << 1) & kWordMask;
  if (dh & kSign) dh = (dh + d) & kWordMask;
  else q |= 1;
  return {((a ^ m) & kSign) ? negate(q) : q, (a & kSign) ? negate(dh) : dh, ov};
}

constexpr AB divide(Word a, Word b, Word m) {
  // The magnitude of the 47-bit dividend (A and B bits 0-22) and of the divisor.
  std::uint64_t n = (std::uint64_t{a} << 23) | (b >> 1);
  if (a & kSign) n = ((std::uint64_t{1} << 47) - n) & ((std::uint64_t{1} << 47) - 1);
  const std::uint64_t d = (m & kSign) ? negate(m) : m;
  if (d == 0 || (n >> 23) >= d || (d & kSign)) return divide_reference(a, b, m);
  const Word q = static_cast<Word>(n / d), r = static_cast<Word>(n % d);
  return {((a ^ m) & kSign) ? negate(q) : q, (a & kSign) ? negate(r) : r, false};
}

}  // namespace sds
