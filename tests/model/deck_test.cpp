// deck_test.cpp — statement 105's card deck: the Appendix E file, the F12.6 rules, and
// clear file:line messages for bad decks.
//
// Example: "3.27,4.48" on card 2 reads as two fields (a comma ends a field early).
//
// Known inaccuracies: none.
#include <gtest/gtest.h>

#include "model/deck.h"
#include "model/number.h"

namespace sds::model {
namespace {

TEST(Deck, AppendixEFileEqualsTheTypedDump) {
  Deck f = read_deck_file(SDS_SOURCE_DIR "/model/data/appendix-e.deck");
  Deck b = appendix_e_deck();
  for (int i = 1; i <= 60; ++i) EXPECT_EQ(f.C[static_cast<size_t>(i)], b.C[static_cast<size_t>(i)]) << "C(" << i << ")";
  EXPECT_EQ(f.C[12], 60.0);
  EXPECT_EQ(f.C[15], 3.27);   // YEXH
  EXPECT_EQ(f.C[16], 4.48);   // YINIT
  EXPECT_EQ(f.C[26], 0.00005);  // H
  EXPECT_EQ(f.C[30], 1500.0);   // PDMAX
  EXPECT_EQ(f.W, 23.57);
  EXPECT_EQ(f.VREC, 6912.0);
  EXPECT_EQ(f.XK5, 4.43);
  EXPECT_EQ(f.AD, 9.621);
}

TEST(Deck, F12Point6Rules) {
  // no decimal point: six implied decimals; blank: zero; comma ends a field
  Deck d = parse_deck("60000000\n3.27,4.48,300.,19.7,14.12,14.7\n\n\n\n\n\n\n", "t");
  EXPECT_DOUBLE_EQ(d.C[12], 60.0);
  EXPECT_EQ(d.C[16], 4.48);
  EXPECT_EQ(d.C[21], 0.0);
  EXPECT_EQ(d.W, 0.0);
  Deck e = parse_deck("  6.0E1\n\n\n\n\n\n\n\n", "t");
  EXPECT_EQ(e.C[12], 60.0);
}

TEST(Deck, BadDecksSayWhere) {
  try {
    parse_deck("60.\n3.27 x\n\n\n\n\n\n\n", "bad.deck");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.deck:2"), std::string::npos) << e.what();
  }
  try {
    parse_deck("60.\n1\n", "short.deck");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("short.deck:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("eight"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_deck("60.\n\n\n\n\n\n\n\n1.\n", "extra.deck"), ModelError);
  EXPECT_THROW(parse_deck("60.  61.\n\n\n\n\n\n\n\n", "two.deck"), ModelError);
  EXPECT_THROW(read_deck_file("/nonexistent/x.deck"), ModelError);
  // an exponent of ten digits is refused as out of range, not overflowed
  EXPECT_THROW(parse_deck("1E9999999999\n\n\n\n\n\n\n\n", "big.deck"), ModelError);
}

}  // namespace
}  // namespace sds::model
