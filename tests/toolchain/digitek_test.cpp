// digitek_test.cpp — toolchain/digitek.h: the original compiler and loader decks run on
// the emulated 920 as their operator did, against the golden SIMH runs of
// ../shared/sds-software (S1-S4). Skipped, with the reason, when the decks are absent.
#include <gtest/gtest.h>

#include "tests/common/shared.h"

#include <fstream>
#include <iterator>
#include <sstream>

#include "emulator/text.h"
#include "loader/digitek_deck.h"
#include "toolchain/digitek.h"

namespace fs = std::filesystem;
using namespace sds;
using namespace sds::toolchain;

namespace {

const fs::path kPack = sds::test::shared_dir() / "sds-software";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
std::vector<std::uint8_t> bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
using text::without_cr;

// The original decks in ../shared (tests/common/shared.h: $SDS920_SHARED, else beside the
// source tree), as find_digitek_decks finds them given that folder.
#define NEED_DECKS()                                                                          \
  SDS_REQUIRE_SHARED("sds-software/decks/fortran/fort", "sds-software/decks/fortran/fldr");    \
  const DeckSearch decks = find_digitek_decks(sds::test::shared_path("sds-software/decks/fortran"), SDS_SOURCE_DIR); \
  if (!decks.ok()) GTEST_SKIP() << decks.error

}  // namespace

TEST(DigitekDecks, MissingDeckSaysWhichAndWhere) {
  const DeckSearch d = find_digitek_decks("/nonexistent/decks", SDS_SOURCE_DIR);
  EXPECT_FALSE(d.ok());
  EXPECT_NE(d.error.find("'fort' is not in /nonexistent/decks (--decks /nonexistent/decks)"), std::string::npos)
      << d.error;
  EXPECT_NE(d.error.find("kenrector/sds-kit"), std::string::npos) << d.error;
}

TEST(DigitekCompile, HelloPunchesTheGoldenDeckAndTypesTheGoldenListing) {
  NEED_DECKS();
  const auto c = digitek_compile(decks.dir, slurp(kPack / "decks/fortran/hello.f"), "hello.f");
  ASSERT_TRUE(c.ok) << c.error;
  ASSERT_EQ(c.units.size(), 1u);
  EXPECT_EQ(c.deck, bytes(kPack / "golden/S2-compile-hello/hello.bo"));
  EXPECT_EQ(c.typed, without_cr(slurp(kPack / "golden/S2-compile-hello/typewriter.txt")));
  EXPECT_NE(c.units[0].listing.find("=     2     13 FORMAT[12H0HELLO WORLD]"), std::string::npos);
  EXPECT_FALSE(c.units[0].syntax_error);
}

TEST(DigitekCompile, FourUnitsOfS4OneRunEach) {
  NEED_DECKS();
  std::string src;
  for (const char* f : {"intrkpmc.f", "accel.f", "drvmain.f", "fmath1.f"}) src += slurp(kPack / "programs" / f);
  const auto c = digitek_compile(decks.dir, src, "s4.f");
  ASSERT_TRUE(c.ok) << c.error;
  ASSERT_EQ(c.units.size(), 4u);
  std::vector<std::uint8_t> golden;
  for (const char* f : {"intrkpmc.bo", "accel.bo", "drvmain.bo", "fmath1.bo"}) {
    auto b = bytes(kPack / "golden/S4-intrkpmc-accel" / f);
    golden.insert(golden.end(), b.begin(), b.end());
  }
  // One punch for the four: the same cards, but the sequence numbers in columns 73-80 run
  // on through the run instead of starting again with each golden deck.
  auto ours = loader::read_digitek_deck(c.deck, "ours"), theirs = loader::read_digitek_deck(golden, "golden");
  ASSERT_TRUE(ours.errors.empty()) << ours.errors[0];
  ASSERT_TRUE(theirs.errors.empty()) << theirs.errors[0];
  ASSERT_EQ(ours.units.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(ours.units[k].code, theirs.units[k].code) << k;
    EXPECT_EQ(ours.units[k].name, theirs.units[k].name);
  }
  EXPECT_EQ(ours.units[1].name, "ACCEL");
  EXPECT_NE(c.units[0].listing.find("  ACCEL     IABS"), std::string::npos) << c.units[0].listing;
}

TEST(DigitekCompile, ASyntaxErrorIsMarkedAndTheRunGoesOn) {
  NEED_DECKS();
  const auto c = digitek_compile(decks.dir, "      X=(1.0\n      Y=2.0\n      END\n      SUBROUTINE S(A)\n"
                                            "      A=1.0\n      RETURN\n      END\n", "e.f");
  ASSERT_TRUE(c.ok) << c.error;
  ASSERT_EQ(c.units.size(), 2u);
  EXPECT_TRUE(c.units[0].syntax_error);
  EXPECT_FALSE(c.units[1].syntax_error);
  EXPECT_NE(c.units[0].listing.find("=     1        X=[1.0\n                     ^\nSYNTAX"), std::string::npos)
      << c.units[0].listing;
}

TEST(DigitekCompile, AUnitWithoutEndIsAnErrorNotAHang) {
  NEED_DECKS();
  const auto c = digitek_compile(decks.dir, "      X=1.0\n", "noend.f");
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.error.find("waiting for cards"), std::string::npos) << c.error;
}

TEST(DigitekLoad, HelloMapsAsGoldenS3) {
  NEED_DECKS();
  const auto l = digitek_load(decks.dir, {bytes(kPack / "golden/S2-compile-hello/hello.bo")});
  ASSERT_TRUE(l.ok) << l.error;
  const auto golden = parse_digitek_map(without_cr(slurp(kPack / "golden/S3-load-run-hello/typewriter.txt")));
  ASSERT_FALSE(golden.empty());
  ASSERT_EQ(l.map.size(), golden.size());
  for (std::size_t k = 0; k < golden.size(); ++k) {
    EXPECT_EQ(l.map[k].name, golden[k].name);
    EXPECT_EQ(l.map[k].origin, golden[k].origin) << golden[k].name;
    EXPECT_EQ(l.map[k].entry, golden[k].entry) << golden[k].name;
    EXPECT_EQ(l.map[k].size, golden[k].size) << golden[k].name;
    EXPECT_EQ(l.map[k].labels, golden[k].labels) << golden[k].name;
  }
  const auto* m = l.find("$$$$$$$$");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(l.image.words[m->origin + 8], 04340211u);  // BRM* 0211: PRINT
  EXPECT_EQ(l.image.words[0211] & 077700000, 000100000u);  // the loader filled 211SYS's slot with a BRU
}

TEST(DigitekLoad, S4MapHasTheMemosSizes) {
  NEED_DECKS();
  std::vector<std::vector<std::uint8_t>> objs;
  for (const char* f : {"drvmain.bo", "intrkpmc.bo", "accel.bo", "fmath1.bo"})
    objs.push_back(bytes(kPack / "golden/S4-intrkpmc-accel" / f));
  const auto l = digitek_load(decks.dir, objs);
  ASSERT_TRUE(l.ok) << l.error;
  ASSERT_NE(l.find("INTRKPMC"), nullptr);
  EXPECT_EQ(l.find("INTRKPMC")->size, 465);
  EXPECT_EQ(l.find("ACCEL")->size, 151);
  EXPECT_EQ(l.find("INTRKPMC")->common, Word{017560});  // 8K: COMMON at 17560 as in the memo
  EXPECT_EQ(l.find("INTRKPMC")->labels.size(), 11u);
}

TEST(DigitekLoad, AMissingSubprogramIsNamed) {
  NEED_DECKS();
  const auto l = digitek_load(decks.dir, {bytes(kPack / "golden/S4-intrkpmc-accel/drvmain.bo")});
  EXPECT_FALSE(l.ok);
  EXPECT_EQ(l.missing, std::vector<std::string>{"INTRKPMC"});
  EXPECT_NE(l.error.find("missing subprograms: INTRKPMC"), std::string::npos) << l.error;
}
