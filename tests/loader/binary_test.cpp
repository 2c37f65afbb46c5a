// binary_test.cpp — the real 1965-66 decks of ../shared/sds-software: every standard
// binary record of the FORTRAN library and run-time parsed with its checksum, the
// library's DEF/REF names listed, routines disassembled, and library decks linked.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "emulator/disasm.h"
#include "loader/assembler.h"
#include "loader/linker.h"
#include "loader/sds_binary.h"
#include "test_util.h"

namespace sds::loader {
namespace {

using test::read_file;
using test::shared;

class Decks : public ::testing::Test {
 protected:
  void SetUp() override {
    SDS_REQUIRE_SHARED("sds-software/decks/fortran/flib_corrected", "sds-software/decks/fortran/frun.bo");
  }
};

const ObjectUnit* find_unit(const DeckReadResult& d, const std::string& name) {
  for (const auto& u : d.units)
    if (u.name == name) return &u;
  return nullptr;
}

TEST_F(Decks, LibraryEveryRecordParsesWithItsChecksum) {
  const auto bytes = read_file(shared("sds-software/decks/fortran/flib_corrected"));
  ASSERT_EQ(bytes.size(), 323u * 160u);
  auto cbn = read_cbn(bytes);
  ASSERT_TRUE(cbn.ok()) << format(cbn.errors);
  int sb = 0, text = 0;
  for (const Card& c : cbn.cards) {
    const CardWords w = card_words(c);
    if (standard_binary(w)) {
      ++sb;
      // A checksum that could fail: flip one data bit and the record is rejected.
      CardWords bad = w;
      bad[1] ^= 1;
      EXPECT_FALSE(standard_binary(bad));
    } else {
      ++text;
      EXPECT_EQ(card_text(c).substr(0, 2), "^2");
    }
  }
  EXPECT_EQ(sb, 267);   // 136 data + 76 DEF/REF + 55 end records
  EXPECT_EQ(text, 56);  // catalog cards, SYS777 included
  auto d = read_standard_binary(bytes, "flib_corrected");
  EXPECT_TRUE(d.errors.empty()) << d.errors.front();
  EXPECT_EQ(d.records.size(), 267u);
  EXPECT_EQ(d.units.size(), 55u);
  EXPECT_EQ(d.end_marker, "777SYS");
  int data = 0, defref = 0, end = 0;
  for (const auto& r : d.records) (r.type == 0 ? data : r.type == 1 ? defref : end) += 1;
  EXPECT_EQ(data, 136);
  EXPECT_EQ(defref, 76);
  EXPECT_EQ(end, 55);
}

TEST_F(Decks, LibraryDefAndRefNames) {
  auto d = read_standard_binary(read_file(shared("sds-software/decks/fortran/flib_corrected")), "flib");
  std::string listing;
  for (const auto& u : d.units) {
    listing += u.name + ":";
    for (const auto& def : u.defs) listing += " " + def.name;
    if (!u.refs.empty()) listing += "  REF";
    for (const auto& r : u.refs) listing += " " + r;
    listing += "\n";
  }
  std::cout << listing;
  const ObjectUnit* pow = find_unit(d, "230SYS");
  ASSERT_TRUE(pow);
  EXPECT_EQ(pow->refs, (std::vector<std::string>{"ALOG", "EXP"}));
  EXPECT_EQ(pow->size, 0152u);
  const ObjectUnit* alog = find_unit(d, "ALOG");
  ASSERT_TRUE(alog);
  std::vector<std::string> alog_defs;
  for (const auto& def : alog->defs) alog_defs.push_back(def.name);
  EXPECT_EQ(alog_defs, (std::vector<std::string>{"ALOG", "ALOGF", "ELOG", "ELOGF"}));
  const ObjectUnit* accept = find_unit(d, "207SYS");
  ASSERT_TRUE(accept);
  EXPECT_EQ(accept->refs, (std::vector<std::string>{"234SYS", "235SYS"}));
  EXPECT_NE(listing.find("SQRT: SQRT"), std::string::npos);
}

TEST_F(Decks, RunTimeDeckParsesAndDisassembles) {
  const auto bytes = read_file(shared("sds-software/decks/fortran/frun.bo"));
  auto d = read_standard_binary(bytes, "frun.bo");
  ASSERT_TRUE(d.errors.empty()) << d.errors.front();
  EXPECT_EQ(d.records.size(), 59u);
  ASSERT_EQ(d.units.size(), 1u);
  const ObjectUnit& rt = d.units[0];
  EXPECT_EQ(rt.size, 02714u);  // the end record's "address past the program"
  ASSERT_FALSE(rt.words.empty());
  EXPECT_EQ(rt.words[0].location, 1u);
  EXPECT_EQ(disassemble(rt.words[0].value), "BRU 365");  // run-time restart (README §4)
  EXPECT_EQ(rt.words[0].reloc, Reloc::Relative);
  // Loaded at 0 as the two-card absolute loader does, 00001 holds BRU 365.
  auto r = link({rt}, {}, LinkOptions{8192, 0, {}});
  ASSERT_TRUE(r.ok()) << r.diagnostics.front().message;
  EXPECT_EQ(r.image.words[1], 00100365u);
}

TEST_F(Decks, CardBytesRoundTrip) {
  const auto bytes = read_file(shared("sds-software/decks/fortran/frun.bo"));
  auto cbn = read_cbn(bytes);
  ASSERT_FALSE(cbn.cards.empty());
  for (const Card& c : cbn.cards) {
    auto again = card_bytes(card_words(c));
    ASSERT_EQ(again.size(), 160u);
    EXPECT_TRUE(std::equal(again.begin() + 1, again.end(), c.begin() + 1));
    EXPECT_EQ(again[0] & 0177, c[0] & 0177);
  }
  auto bad = bytes;
  bad[5] ^= 1;
  EXPECT_NE(read_cbn(bad).errors.at(0).str().find("card 1 column 3: byte 5 has even parity"), std::string::npos);
  bad.pop_back();
  EXPECT_NE(read_cbn(bad).errors.at(0).str().find("not a whole number of 160-byte cards"), std::string::npos);
}

// Each error of a deck at its place: the file, the card (and the column for a punch).
TEST_F(Decks, ErrorsNameTheFileAndTheCard) {
  const auto bytes = read_file(shared("sds-software/decks/fortran/frun.bo"));
  // A byte with even parity: card 2, its column 4 (bytes 6 and 7).
  auto bad = bytes;
  bad[160 + 7] ^= 1;
  auto d = read_standard_binary(bad, "frun.bo");
  ASSERT_EQ(d.errors.size(), 1u);
  EXPECT_EQ(d.errors[0].file, "frun.bo");
  EXPECT_TRUE(d.errors[0].card);
  EXPECT_EQ(d.errors[0].pos.line, 2);
  EXPECT_EQ(d.errors[0].pos.col, 4);
  EXPECT_EQ(d.errors[0].str(), "frun.bo: card 2 column 4: byte 7 has even parity\n");
  EXPECT_FALSE(d.ok());
  // A truncated deck: not a whole card; the file, no card.
  std::vector<std::uint8_t> cut(bytes.begin(), bytes.end() - 40);
  d = read_standard_binary(cut, "cut.bo");
  ASSERT_EQ(d.errors.size(), 1u);
  EXPECT_EQ(d.errors[0].file, "cut.bo");
  EXPECT_EQ(d.errors[0].pos.line, 0);
  EXPECT_EQ(d.errors[0].headline(), "cut.bo: size " + std::to_string(cut.size()) +
                                        " is not a whole number of 160-byte cards");
  // A record of a type the loader does not take (POP definitions, type 2), its checksum
  // made good: at its card.
  auto cbn = read_cbn(bytes);
  std::size_t at = 0;
  for (; at < cbn.cards.size(); ++at)
    if (standard_binary(card_words(cbn.cards[at])) && (card_words(cbn.cards[at])[0] >> 21) == 0) break;
  ASSERT_LT(at, cbn.cards.size());
  CardWords w = card_words(cbn.cards[at]);
  const int n = static_cast<int>((w[0] >> 15) & 077);
  w[0] = (w[0] & 017777777) | (Word{2} << 21);
  w[0] = (w[0] & ~Word{07777}) | record_checksum(w, n);
  ASSERT_TRUE(standard_binary(w));
  auto pop = bytes;
  const auto card = card_bytes(w);
  std::copy(card.begin(), card.end(), pop.begin() + static_cast<std::ptrdiff_t>(at * 160));
  d = read_standard_binary(pop, "pop.bo");
  ASSERT_FALSE(d.errors.empty());
  EXPECT_EQ(d.errors[0].pos.line, static_cast<int>(at + 1));
  EXPECT_EQ(d.errors[0].str(),
            "pop.bo: card " + std::to_string(at + 1) + ": POP definition records are not supported\n");
}

TEST_F(Decks, LinkingPullsLibraryDecksAndResolvesTheirRefChains) {
  auto d = read_standard_binary(read_file(shared("sds-software/decks/fortran/flib_corrected")), "flib");
  ASSERT_TRUE(d.errors.empty());
  // The library's names (207SYS) are not symbols of this language, so the main program
  // is built directly: one word BRM 207SYS, as the compiler's transfer vector would be.
  ObjectUnit m;
  m.name = "MAIN";
  m.source = "main";
  m.size = 2;
  m.refs = {"207SYS", "230SYS"};
  m.words.push_back({Section::Relocatable, 0, 04300000, Reloc::External, "207SYS"});
  m.words.push_back({Section::Relocatable, 1, 04300000, Reloc::External, "230SYS"});
  auto r = link({m}, d.units, LinkOptions{8192, 03206, {}});
  ASSERT_TRUE(r.ok()) << r.diagnostics.front().message;
  std::vector<std::string> names;
  for (const auto& p : r.units) names.push_back(p.name);
  // Pass 1 pulls what MAIN names (library order), pass 2 what those need (230SYS: ALOG,
  // EXP; 207SYS: 234SYS, 235SYS), pass 3 what 234SYS needs (236SYS).
  EXPECT_EQ(names, (std::vector<std::string>{"MAIN", "230SYS", "207SYS", "ALOG", "EXP", "234SYS", "235SYS",
                                             "236SYS"}));
  EXPECT_EQ(r.image.words[03206], 04300000u | r.entries.at("207SYS"));
  // Every use on a REF chain now addresses the routine it names.
  const ObjectUnit* pow = find_unit(d, "230SYS");
  const PlacedUnit& pp = r.units[1];
  int uses = 0;
  for (const auto& w : pow->words)
    if (w.reloc == Reloc::External) {
      ++uses;
      EXPECT_EQ(r.image.words[pp.origin + w.location] & kAddrMask, r.entries.at(w.external)) << w.external;
      EXPECT_EQ(disassemble(r.image.words[pp.origin + w.location]).substr(0, 3), "BRM");
    }
  EXPECT_GE(uses, 2);
  EXPECT_EQ(r.units[2].origin, pp.origin + pow->size);
  EXPECT_NE(r.map.find("230SYS\t03210\t\t00106\t"), std::string::npos) << r.map;
}

// write_standard_binary (sds920 asm --deck): every library deck punched again reads back
// as the same unit (words, relocation, REF chains, DEFs, size), and so does an assembled one.
TEST_F(Decks, PunchedAgainEveryLibraryDeckReadsBackTheSame) {
  auto d = read_standard_binary(read_file(shared("sds-software/decks/fortran/flib_corrected")), "flib");
  ASSERT_TRUE(d.errors.empty());
  auto a = assemble(" IDENT DEMO\n DEF DEMO,E2\n REF SQRT,EXP\nDEMO DATA 0\n BRM SQRT\n BRM EXP\n BRM SQRT\n"
                    "E2 LDA =5\n BSS 30\n STA *-1\n BRR DEMO\n AORG 0231\n BRU E2\n END\n", "demo.s");
  ASSERT_TRUE(a.ok()) << a.errors();
  d.units.push_back(*a.unit);
  for (const ObjectUnit& u : d.units) {
    const auto b = write_standard_binary(u);
    ASSERT_TRUE(b.ok()) << b.errors[0];
    const auto back = read_standard_binary(b.bytes, u.name);
    ASSERT_TRUE(back.errors.empty()) << back.errors[0];
    ASSERT_EQ(back.units.size(), 1u);
    const ObjectUnit& v = back.units[0];
    EXPECT_EQ(v.name, u.name);
    EXPECT_EQ(v.size, u.size) << u.name;
    ASSERT_EQ(v.defs.size(), u.defs.size()) << u.name;
    for (std::size_t k = 0; k < u.defs.size(); ++k)
      EXPECT_TRUE(v.defs[k].name == u.defs[k].name && v.defs[k].value == u.defs[k].value) << u.name;
    std::map<std::pair<int, Word>, const ObjectWord*> want;
    for (const ObjectWord& w : u.words) want[{static_cast<int>(w.section), w.location}] = &w;
    ASSERT_EQ(v.words.size(), u.words.size()) << u.name;
    for (const ObjectWord& w : v.words) {
      const ObjectWord& x = *want.at({static_cast<int>(w.section), w.location});
      EXPECT_TRUE(w.value == x.value && w.reloc == x.reloc && w.external == x.external)
          << u.name << " at " << octal(w.location, 5) << ": " << octal(w.value, 8) << " vs " << octal(x.value, 8);
    }
  }
}

TEST(StandardBinary, WhatTheFormatCannotCarryIsAnError) {
  auto common = assemble(" IDENT C\nX CEQU 077600\n LDA X\n END\n", "c.s");
  ASSERT_TRUE(common.ok());
  auto r = write_standard_binary(*common.unit);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors[0].str().find("refers to COMMON"), std::string::npos) << r.errors[0];
  EXPECT_EQ(r.errors[0].file, "C");  // the unit
  EXPECT_TRUE(r.bytes.empty());
  auto offset = assemble(" IDENT O\n REF F\n NOP\n BRM F+2\n END\n", "o.s");
  ASSERT_TRUE(offset.ok());
  r = write_standard_binary(*offset.unit);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors[0].str().find("has an offset"), std::string::npos) << r.errors[0];
}

}  // namespace
}  // namespace sds::loader
