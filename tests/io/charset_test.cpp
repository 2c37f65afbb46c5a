// The SDS internal code, Hollerith and parity tables against the reference's facts.
#include <gtest/gtest.h>

#include "emulator/io/charset.h"

using namespace sds::io;

TEST(Charset, InternalCodeToAsciiAsSimhPrintsIt) {  // sds-software README §8
  EXPECT_EQ(sds_to_ascii(000), '0');
  EXPECT_EQ(sds_to_ascii(011), '9');
  EXPECT_EQ(sds_to_ascii(021), 'A');
  EXPECT_EQ(sds_to_ascii(051), 'R');
  EXPECT_EQ(sds_to_ascii(062), 'S');
  EXPECT_EQ(sds_to_ascii(071), 'Z');
  EXPECT_EQ(sds_to_ascii(017), '%');   // check mark
  EXPECT_EQ(sds_to_ascii(037), '@');   // stop code
  EXPECT_EQ(sds_to_ascii(057), '^');   // triangle
  EXPECT_EQ(sds_to_ascii(035), '[');
  EXPECT_EQ(sds_to_ascii(060), ' ');
  EXPECT_EQ(sds_to_ascii(077), '#');
}

TEST(Charset, KeyboardIsTheInverseForPrintableKeys) {
  for (unsigned c = 0; c < 64; ++c) {
    if (c == 012 || c == 060 || c == 032 || c == 052 || c == 072) continue;
    auto back = ascii_to_sds(sds_to_ascii(c));
    ASSERT_TRUE(back.has_value()) << c;
    EXPECT_EQ(*back, c) << "code " << c;
  }
  EXPECT_EQ(*ascii_to_sds(' '), 012u);
  EXPECT_EQ(*ascii_to_sds('\r'), 052u);
  EXPECT_EQ(*ascii_to_sds('a'), 021u);
  EXPECT_FALSE(ascii_to_sds('{').has_value());
}

TEST(Charset, HollerithToInternalCode) {  // sds920.md §7.7
  EXPECT_EQ(hollerith_to_sds(0), 060u);            // blank column
  EXPECT_EQ(hollerith_to_sds(0x200), 000u);        // 0 alone
  EXPECT_EQ(hollerith_to_sds(0x100), 001u);        // 1
  EXPECT_EQ(hollerith_to_sds(0x800 | 0x100), 021u);  // 12-1 = A
  EXPECT_EQ(hollerith_to_sds(0x400 | 0x100), 041u);  // 11-1 = J
  EXPECT_EQ(hollerith_to_sds(0x200 | 0x080), 062u);  // 0-2 = S
  EXPECT_EQ(hollerith_to_sds(0x800), 020u);        // 12 = +
  EXPECT_EQ(hollerith_to_sds(0x400), 040u);        // 11 = -
  EXPECT_EQ(hollerith_to_sds(0x040 | 0x002), 013u);  // 3-8 = '='
  EXPECT_EQ(hollerith_to_sds(0x600), 052u);        // 11-0
  EXPECT_EQ(hollerith_to_sds(0x100 | 0x080), kIllegalPunch);  // 1-2 double punch
  EXPECT_EQ(hollerith_to_sds(0xc00), kIllegalPunch);          // 12-11
}

TEST(Charset, PunchAndReadAreInverse) {
  for (unsigned c = 0; c < 64; ++c) {
    if (c == 012 || c == 052 || c == 032 || c == 072) continue;  // no single Hollerith form
    EXPECT_EQ(hollerith_to_sds(sds_to_hollerith(c)), c) << "code " << c;
  }
}

TEST(Charset, TextDeckPunchesFollowThe026FortranTable) {  // README §3.3
  EXPECT_EQ(*text_to_hollerith('P'), 02004u);  // README's example: rows 11 and 7
  EXPECT_EQ(*text_to_hollerith('('), 0x200u | 0x020 | 0x002);
  EXPECT_EQ(*text_to_hollerith(')'), 0x800u | 0x020 | 0x002);
  EXPECT_EQ(*text_to_hollerith(' '), 0u);
  EXPECT_EQ(hollerith_to_sds(*text_to_hollerith(')')), 034u);
  EXPECT_EQ(hollerith_to_sds(*text_to_hollerith('*')), 054u);
  EXPECT_FALSE(text_to_hollerith('{').has_value());
}

TEST(Charset, OddParity) {
  EXPECT_EQ(odd_parity(0), 0100u);
  EXPECT_EQ(odd_parity(1), 001u);
  EXPECT_EQ(odd_parity(3), 0103u);
  EXPECT_TRUE(cbn_byte_ok(0x40));
  EXPECT_FALSE(cbn_byte_ok(0x00));
  EXPECT_TRUE(cbn_byte_ok(0xc3 & 0x7f));
}
