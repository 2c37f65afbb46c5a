// digitek_deck_test.cpp — loader/digitek_deck.h on the original compiler's object decks of
// the golden runs (../shared/sds-software golden S1, S2, S4): every deck read, punched
// back card for card, and laid out as the original loader's map of S3/S4 says (sizes,
// BASE, every statement label's address). The word-for-word check against the original
// loader's memory is tests/fortran/digitek_diff_test.cpp (it runs the loader deck).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "emulator/text.h"
#include "loader/digitek_deck.h"
#include "loader/linker.h"
#include "loader/sds_binary.h"
#include "test_util.h"

namespace sds::loader {
namespace {

using test::read_file;
using test::shared;

class DigitekDeck : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(shared("sds-software/golden/S4-intrkpmc-accel/intrkpmc.bo")))
      GTEST_SKIP() << "../shared/sds-software is not beside the checkout";
  }
};

std::string text_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return text::without_cr(ss.str());
}

// The 1966 loader's map in a golden typeout: unit -> (origin, last, base, labels).
struct MapLine {
  Word origin = 0, last = 0, base = 0;
  std::map<int, Word> labels;
};
std::map<std::string, MapLine> golden_map(const std::string& text) {
  std::map<std::string, MapLine> out;
  std::map<int, Word> pending;
  std::istringstream in(text);
  std::regex lab("^=\\s+(\\d+)\\s+([0-7]{5})\\s*$");
  std::regex unit("^([A-Z0-9$]{1,8})\\s+([0-7]{5})\\s+([0-7]{5})\\s+([0-7]{5})\\s+\\d+(\\s+[0-7]{5})?\\s+([0-7]{5})\\s*$");
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    if (std::regex_match(line, m, lab)) {
      pending[std::stoi(m[1])] = static_cast<Word>(std::stoul(m[2], nullptr, 8));
    } else if (std::regex_match(line, m, unit)) {
      MapLine u;
      u.origin = static_cast<Word>(std::stoul(m[3], nullptr, 8));
      u.last = static_cast<Word>(std::stoul(m[4], nullptr, 8));
      u.base = static_cast<Word>(std::stoul(m[6], nullptr, 8));
      u.labels = pending;
      pending.clear();
      out[m[1]] = u;
    }
  }
  return out;
}

const char* kDecks[] = {"golden/S1-compile-fiiexample/fiiexample.bo", "golden/S2-compile-hello/hello.bo",
                        "golden/S4-intrkpmc-accel/intrkpmc.bo", "golden/S4-intrkpmc-accel/accel.bo",
                        "golden/S4-intrkpmc-accel/drvmain.bo", "golden/S4-intrkpmc-accel/fmath1.bo"};

}  // namespace

TEST_F(DigitekDeck, EveryGoldenDeckReadsAndPunchesBackCardForCard) {
  for (const char* d : kDecks) {
    const auto bytes = read_file(shared(std::string("sds-software/") + d));
    ASSERT_TRUE(looks_like_digitek_deck(bytes)) << d;
    auto r = read_digitek_deck(bytes, d);
    ASSERT_TRUE(r.errors.empty()) << r.errors[0];
    ASSERT_EQ(r.units.size(), 1u) << d;
    EXPECT_EQ(punch_digitek_deck(r.units), bytes) << d;  // checksums, sequence numbers, buffer tails
    auto o = digitek_to_object(r.units[0]);
    EXPECT_TRUE(o.errors.empty()) << o.errors[0];
  }
  // a standard binary deck is not one
  EXPECT_FALSE(looks_like_digitek_deck(read_file(shared("sds-software/decks/fortran/frun.bo"))));
}

TEST_F(DigitekDeck, HelloItemByItem) {
  auto r = read_digitek_deck(read_file(shared("sds-software/golden/S2-compile-hello/hello.bo")), "hello.bo");
  ASSERT_EQ(r.units.size(), 1u);
  const DigitekUnit& u = r.units[0];
  EXPECT_TRUE(u.main);
  EXPECT_EQ(u.name, "$$$$$$$$");
  // PRINT 13: BRM* 0211, the FORMAT's address (internal label 0), BRM* 0223; 13 FORMAT:
  // label 0, statement label 13, BRU around the 5 text words; END: BRM* 0203; an empty pool
  const std::vector<Word> code = {00500211, 040007070, 00500223, 040307070, 016000015, 040107071,
                                  01100005, 035010230, 000302543, 043461266, 046514324, 055121212,
                                  040307071, 00500203, 01100000};
  EXPECT_EQ(u.code, code);
  auto o = digitek_to_object(u);
  ASSERT_TRUE(o.errors.empty()) << o.errors[0];
  EXPECT_EQ(o.unit.size, 18u);   // the loader's map (golden S3): 18 words
  EXPECT_EQ(*o.unit.base, 18u);  // no data: BASE is past the code
  const auto words = test::rel_words(o.unit);
  EXPECT_EQ(words[0], 04000000u + 18);  // link word: main program, origin of the next unit
  EXPECT_EQ(words[8], 04340211u);       // BRM* 0211
  EXPECT_EQ(words[9], 040000000u + 11); // the FORMAT's BRU word, relocatable, bit 0 kept
  EXPECT_EQ(words[11], 040100000u + 17); // BRU around the text to the END's BRM* 0203
  EXPECT_EQ(words[17], 04340203u);
  EXPECT_EQ(o.labels, (std::vector<std::pair<int, Word>>{{13, 11}}));
  EXPECT_NE(std::find(o.unit.refs.begin(), o.unit.refs.end(), "211SYS"), o.unit.refs.end());
}

TEST_F(DigitekDeck, SizesBaseAndLabelsAreTheOriginalLoaders) {
  auto s4 = golden_map(text_of(shared("sds-software/golden/S4-intrkpmc-accel/typewriter.txt")));
  auto s3 = golden_map(text_of(shared("sds-software/golden/S3-load-run-hello/typewriter.txt")));
  ASSERT_EQ(s4.count("INTRKPMC"), 1u);
  const std::pair<const char*, MapLine*> cases[] = {
      {"golden/S4-intrkpmc-accel/intrkpmc.bo", &s4["INTRKPMC"]}, {"golden/S4-intrkpmc-accel/accel.bo", &s4["ACCEL"]},
      {"golden/S4-intrkpmc-accel/drvmain.bo", &s4["$$$$$$$$"]},  {"golden/S4-intrkpmc-accel/fmath1.bo", &s4["FMATH1"]},
      {"golden/S2-compile-hello/hello.bo", &s3["$$$$$$$$"]}};
  for (const auto& [deck, want] : cases) {
    auto r = read_digitek_deck(read_file(shared(std::string("sds-software/") + deck)), deck);
    ASSERT_EQ(r.units.size(), 1u);
    auto o = digitek_to_object(r.units[0]);
    EXPECT_EQ(o.unit.size, want->last - want->origin + 1) << deck;
    EXPECT_EQ(*o.unit.base, want->base - want->origin) << deck;
    std::map<int, Word> labels;
    for (auto [n, at] : o.labels) labels[n] = want->origin + at;
    EXPECT_EQ(labels, want->labels) << deck;
  }
  EXPECT_EQ(s4["INTRKPMC"].labels.size(), 11u);
}

TEST_F(DigitekDeck, OurLinkerLoadsTheOriginalsDecksWithTheOriginalLibrary) {
  // The S4 units with the 1965-66 library, placed as the 1966 loader placed them (main
  // program first at 03206, after the 1963 run-time): the same sizes, in the same order.
  std::vector<ObjectUnit> units;
  for (const char* d : {"drvmain.bo", "intrkpmc.bo", "accel.bo", "fmath1.bo"}) {
    auto r = read_digitek_deck(read_file(shared(std::string("sds-software/golden/S4-intrkpmc-accel/") + d)), d);
    ASSERT_EQ(r.units.size(), 1u);
    units.push_back(digitek_to_object(r.units[0]).unit);
  }
  auto lib = read_standard_binary(read_file(shared("sds-software/decks/fortran/flib_corrected")), "flib");
  ASSERT_TRUE(lib.errors.empty());
  LinkOptions opt;
  opt.origin = 03206;
  auto l = link(units, lib.units, opt);
  ASSERT_TRUE(l.ok()) << l.diagnostics[0].message;
  ASSERT_GE(l.units.size(), 4u);
  EXPECT_EQ(l.units[1].name, "INTRKPMC");
  EXPECT_EQ(l.units[1].origin, 03232u);  // the golden map: INTRKPMC at 03232, ACCEL at 04153
  EXPECT_EQ(l.units[2].origin, 04153u);
  EXPECT_EQ(l.entries.at("ACCEL"), 04163u);  // ENTRY in the golden map
}

TEST_F(DigitekDeck, BadDecksSayWhereAndWhy) {
  auto bytes = read_file(shared("sds-software/golden/S1-compile-fiiexample/fiiexample.bo"));
  // a truncated deck: the stream ends inside the code
  std::vector<std::uint8_t> two(bytes.begin(), bytes.begin() + 2 * 160);
  auto r = read_digitek_deck(two, "cut.bo");
  ASSERT_FALSE(r.errors.empty());
  EXPECT_EQ(r.errors[0].str(), "cut.bo: card 2: the deck ends inside the code\n");
  EXPECT_EQ(r.errors[0].file, "cut.bo");
  EXPECT_TRUE(r.errors[0].card);
  EXPECT_EQ(r.errors[0].pos.line, 2);
  // a damaged word: the checksum says so
  auto c = read_cbn(bytes).cards;
  CardWords w = card_words(c[1]);
  w[5] ^= 1;
  auto b = card_bytes(w);
  std::copy(b.begin(), b.end(), bytes.begin() + 160);
  r = read_digitek_deck(bytes, "bad.bo");
  ASSERT_FALSE(r.errors.empty());
  EXPECT_NE(r.errors[0].str().find("bad.bo: card 2: checksum"), std::string::npos) << r.errors[0];
  EXPECT_EQ(r.errors[0].pos.line, 2);
  EXPECT_FALSE(r.ok());
  // a card of another kind in the deck (a standard binary card, word 0 not a Digitek
  // card's): at that card
  auto other = read_file(shared("sds-software/decks/fortran/frun.bo"));
  std::vector<std::uint8_t> mixed = bytes;
  mixed.resize(2 * 160);
  std::copy(other.begin(), other.begin() + 160, mixed.begin() + 160);
  r = read_digitek_deck(mixed, "mixed.bo");
  ASSERT_FALSE(r.errors.empty());
  EXPECT_EQ(r.errors[0].pos.line, 2);
  EXPECT_NE(r.errors[0].str().find("mixed.bo: card 2: not a FORTRAN object card"), std::string::npos) << r.errors[0];
}

}  // namespace sds::loader
