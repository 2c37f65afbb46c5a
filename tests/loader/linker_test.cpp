// linker_test.cpp — placement, relocation, COMMON shared by several units, library
// search to closure, the memo-style map, and every link error naming its unit.
#include <gtest/gtest.h>

#include "loader/linker.h"
#include "test_util.h"

namespace sds::loader {
namespace {

using test::must_assemble;

ObjectUnit unit(const std::string& src, const std::string& file) { return must_assemble(src, file); }

TEST(Linker, PlacesUnitsUpwardAndRelocates) {
  auto a = unit(
      "         IDENT  MAIN\n"
      "         REF    SUB\n"
      "START    LDA    X\n"
      "         BRM    SUB+1\n"
      "         HLT\n"
      "X        DATA   X\n"
      "         END    START\n",
      "main.s");
  auto b = unit(
      "         IDENT  SUB\n"
      "         DEF    SUB\n"
      "SUB      DATA   0\n"
      "         BRR    SUB\n"
      "         END\n",
      "sub.s");
  LinkOptions opt;
  opt.origin = 01000;
  auto r = link({a, b}, {}, opt);
  ASSERT_TRUE(r.ok()) << r.diagnostics.front().message;
  ASSERT_EQ(r.units.size(), 2u);
  EXPECT_EQ(r.units[0].origin, 01000u);
  EXPECT_EQ(r.units[1].origin, 01004u);
  EXPECT_EQ(r.entries.at("SUB"), 01004u);
  EXPECT_EQ(r.image.words[01000], 07601003u);
  EXPECT_EQ(r.image.words[01001], 04301005u);  // SUB+1
  EXPECT_EQ(r.image.words[01003], 01003u);     // DATA X, relocated
  EXPECT_EQ(r.image.words[01005], 05101004u);  // BRR SUB
  EXPECT_EQ(r.image.start, 01000u);
  EXPECT_EQ(r.image.count(), 6u);
}

// The memo's COMMON (fortran2.md §5.2): C(60) at 77610, A 77600, B 77570, D 77560; two
// units share it and the loader maps the compiler's addresses to the installed memory.
const char* kMainWithCommon =
    "         IDENT  MAIN\n"
    "         REF    INIT\n"
    "C        CEQU   077610\n"
    "A        CEQU   077600\n"
    "B        CEQU   077570\n"
    "D        CEQU   077560\n"
    "START    BRM    INIT\n"
    "         LDA    C+2\n"
    "         STA    D\n"
    "         HLT\n"
    "         END    START\n";
const char* kInitWithCommon =
    "         IDENT  INIT\n"
    "         DEF    INIT\n"
    "C        CEQU   077610\n"
    "D        CEQU   077560\n"
    "INIT     DATA   0\n"
    "         LDA    =5\n"
    "         STA    C+2\n"
    "         STA    D+7\n"
    "         BRR    INIT\n"
    "         END\n";

TEST(Linker, CommonSharedByUnitsLandsAtTheTopOfEachMemorySize) {
  auto a = unit(kMainWithCommon, "main.s");
  auto b = unit(kInitWithCommon, "init.s");
  for (std::size_t mem : {8192u, 16384u}) {
    LinkOptions opt;
    opt.memory_words = mem;
    opt.origin = 02730;
    auto r = link({a, b}, {}, opt);
    ASSERT_TRUE(r.ok()) << r.diagnostics.front().message;
    const Word top = mem == 8192 ? 017000 : 037000;
    EXPECT_EQ(r.common_size, 144u);
    EXPECT_EQ(r.common_base, top + 0560);
    EXPECT_EQ(r.image.words[02731], 07600000u | (top + 0612));  // MAIN: LDA C+2
    EXPECT_EQ(r.image.words[02732], 03500000u | (top + 0560));  // MAIN: STA D
    EXPECT_EQ(r.image.words[02736], 03500000u | (top + 0612));  // INIT: STA C+2
    EXPECT_EQ(r.image.words[02737], 03500000u | (top + 0567));  // INIT: STA D+7
  }
}

TEST(Linker, MapFollowsTheMemoAppendixDLayout) {
  auto a = unit(std::string(kMainWithCommon), "main.s");
  auto b = unit(std::string(kInitWithCommon), "init.s");
  LinkOptions opt;
  opt.origin = 02730;
  auto r = link({a, b}, {}, opt);
  ASSERT_TRUE(r.ok());
  // MAIN 02730-02733 (4 words), INIT 02734-02741 (5 + literal 5): first free 02742.
  const std::string want =
      "NAME\tOCTAL ENTRY\tOCTAL BASE\tDEC SIZE\tDEC PROG\n"
      "920 CORE\t0000\t17777\t08192\t\n"
      "USED MEM\t\t\t01650\t\n"
      "ERASABLE\t02742\t\t06542\t\n"
      "COMMON\t17560\t\t00144\t\n"
      "MAIN\t02730\t\t00004\t\n"
      "INIT\t02734\t\t00006\t\n"
      "\nCOMMON ALLOCATION\n\n"
      "77610 C\t77600 A\t77570 B\t77560 D\n"
      "\nSUBPROGRAMS REQUIRED\n\n"
      "INIT\n";
  EXPECT_EQ(r.map, want);
  // The memo's arithmetic: USED MEM = core - ERASABLE, ERASABLE = COMMON base - first free.
  EXPECT_EQ(8192 - (017560 - 02742), 1650);
}

TEST(Linker, BaseColumnAndDecProgForUnitsWithABase) {
  auto a = unit(
      " IDENT MAIN\nSTART HLT\n BSS 0100\nBASE DATA 0\n END START\n", "m.s");
  auto r = link({a}, {}, LinkOptions{8192, 02730, {}});
  ASSERT_TRUE(r.ok());
  EXPECT_NE(r.map.find("MAIN\t02730\t03031\t00066\t00065\n"), std::string::npos) << r.map;
}

TEST(Linker, LibrarySearchRepeatsUntilClosureAndPullsOnlyWhatIsNeeded) {
  auto main = unit(" IDENT MAIN\n REF F1\nS BRM F1\n HLT\n END S\n", "main.s");
  // Library order makes a single pass insufficient: F1 needs F2, F2 needs F3.
  std::vector<ObjectUnit> lib = {
      unit(" IDENT L3\n DEF F3\nF3 DATA 0\n BRR F3\n END\n", "l3.s"),
      unit(" IDENT L2\n DEF F2\n REF F3\nF2 DATA 0\n BRM F3\n BRR F2\n END\n", "l2.s"),
      unit(" IDENT L1\n DEF F1\n REF F2\nF1 DATA 0\n BRM F2\n BRR F1\n END\n", "l1.s"),
      unit(" IDENT L4\n DEF F4\nF4 DATA 0\n BRR F4\n END\n", "l4.s"),
  };
  auto r = link({main}, lib, LinkOptions{8192, 01000, {}});
  ASSERT_TRUE(r.ok()) << r.diagnostics.front().message;
  std::vector<std::string> names;
  for (const auto& p : r.units) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"MAIN", "L1", "L2", "L3"}));
  EXPECT_FALSE(r.entries.count("F4"));
  EXPECT_TRUE(r.units[1].from_library);
  EXPECT_EQ(r.image.words[01000], 04300000u | r.entries.at("F1"));
  EXPECT_EQ(r.image.words[r.entries.at("F2") + 1], 04300000u | r.entries.at("F3"));
}

TEST(Linker, DefaultOriginFollowsTheAbsoluteResidentPart) {
  auto resident = unit(" IDENT RES\n AORG 0100\n BRU 0200\n AORG 0200\n HLT\n DATA 1,2\n END\n", "res.s");
  auto main = unit(" IDENT MAIN\nS HLT\n END S\n", "main.s");
  auto r = link({resident, main}, {}, LinkOptions{});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.units[1].origin, 0203u);
  EXPECT_EQ(r.image.start, 0203u);
  auto alone = link({main}, {}, LinkOptions{});
  EXPECT_EQ(alone.units[0].origin, 02730u);  // the memo's main program origin
}

TEST(Linker, UndefinedExternalNamesTheUnit) {
  auto main = unit(" IDENT MAIN\n REF NOPE\n BRM NOPE\n END\n", "main.s");
  auto r = link({main}, {}, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics.front().message, "undefined external NOPE (referenced by unit MAIN (main.s))");
}

TEST(Linker, MemoryOverflowNamesTheUnit) {
  auto a = unit(" IDENT SMALL\n BSS 010\n END\n", "a.s");
  auto big = unit(" IDENT BIG\nC CEQU 077000\n LDA C\n BSS 04100\n END\n", "big.s");
  auto r = link({a, big}, {}, LinkOptions{4096, 02730, {}});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.diagnostics.front().message.find("memory overflow: unit BIG (big.s)"), std::string::npos) << r.diagnostics.front().message;
  EXPECT_NE(r.diagnostics.front().message.find("COMMON starts at 07000"), std::string::npos) << r.diagnostics.front().message;
}

TEST(Linker, DuplicateEntryPointsAndOverlapsAreErrors) {
  auto a = unit(" IDENT A\n DEF X\nX DATA 0\n END\n", "a.s");
  auto b = unit(" IDENT B\n DEF X\nX DATA 0\n END\n", "b.s");
  auto r = link({a, b}, {}, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics.front().message, "entry point X is defined by both unit A (a.s) and unit B (b.s)");
  auto p = unit(" IDENT P\n AORG 0300\n DATA 1\n END\n", "p.s");
  auto q = unit(" IDENT Q\n AORG 0300\n DATA 2\n END\n", "q.s");
  auto o = link({p, q}, {}, {});
  ASSERT_FALSE(o.ok());
  EXPECT_EQ(o.diagnostics.front().message, "unit Q (q.s) overlaps unit P (p.s) at 00300");
}

TEST(Linker, BadMemorySizeAndEmptyInput) {
  EXPECT_FALSE(link({}, {}, {}).ok());
  auto a = unit(" DATA 1\n END\n", "a.s");
  auto r = link({a}, {}, LinkOptions{5000, {}, {}});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.diagnostics.front().message.find("not 4K, 8K, 12K or 16K"), std::string::npos);
}

TEST(ObjectFormat, WritesAndReadsBackEveryField) {
  auto u = must_assemble(
      " IDENT FULL\n DEF E\n REF X\nC CEQU 077600\n COMMON 020\nE LDA C\n BRM X+2\nBASE DATA E\n"
      " AORG 0100\n DATA 7\n END E\n",
      "full.s");
  const std::string text = write_object(u);
  auto back = read_objects(text + write_object(u), "full.rel");
  ASSERT_TRUE(back.errors.empty()) << back.errors.front();
  ASSERT_EQ(back.units.size(), 2u);
  const ObjectUnit& v = back.units[0];
  EXPECT_EQ(write_object(v).substr(text.find("SIZE")), text.substr(text.find("SIZE")));
  EXPECT_EQ(v.name, "FULL");
  EXPECT_EQ(v.common, 020u);
  EXPECT_EQ(v.base, 2u);
  ASSERT_EQ(v.words.size(), 4u);
  EXPECT_EQ(v.words[1].external, "X");
  EXPECT_EQ(v.words[3].section, Section::Absolute);
}

TEST(ObjectFormat, MalformedObjectsGiveLocatedErrors) {
  struct Case {
    const char* text;
    const char* message;
  } cases[] = {
      {"garbage\n", "full.rel:1: not an object file"},
      {"SDSREL 2\n", "full.rel:1: unsupported object format version"},
      {"SDSREL 1\nUNIT A\nW R 00000 7777777777 -\nENDUNIT\n", "full.rel:3: bad W record"},
      {"SDSREL 1\nUNIT A\nW R 00000 00000000 Q\nENDUNIT\n", "full.rel:3: bad relocation mark 'Q'"},
      {"SDSREL 1\nUNIT A\nW R 00000 00000000 X SQRT\nENDUNIT\n", "full.rel:3: external SQRT used but not declared"},
      {"SDSREL 1\nUNIT A\nSIZE 9\nENDUNIT\n", "full.rel:3: SIZE needs an octal number"},
      {"SDSREL 1\nUNIT A\n", "unit A has no ENDUNIT"},
      {"SDSREL 1\nDEF X R 0\n", "full.rel:2: record DEF outside a UNIT"},
      {"SDSREL 1\nUNIT A\nFROB\nENDUNIT\n", "full.rel:3: unknown record FROB"},
  };
  for (const Case& c : cases) {
    auto r = read_objects(c.text, "full.rel");
    ASSERT_FALSE(r.errors.empty()) << c.text;
    EXPECT_NE(r.errors.front().str().find(c.message), std::string::npos) << r.errors.front();
    EXPECT_EQ(r.errors.front().file, "full.rel");
    // The line as the message says it ("full.rel:3: ...").
    const std::string m = c.message;
    if (m.rfind("full.rel:", 0) == 0) {
      EXPECT_EQ(r.errors.front().pos.line, std::stoi(m.substr(9))) << m;
    }
  }
}

TEST(ImageFormat, WritesReadsAndRejectsBadImages) {
  Image im(8192);
  im.set(01000, 07600200);
  im.set(01001, 0);
  im.set(0100, 00100200);
  im.start = 01000;
  const std::string text = write_image(im);
  EXPECT_EQ(text,
            "SDSIMG 1\nMEMORY 8192\nSTART 01000\nBLOCK 00100 1\n00100200\nBLOCK 01000 2\n07600200 00000000\nEND\n");
  auto back = read_image(text, "p.img");
  ASSERT_TRUE(back.image) << back.error;
  EXPECT_EQ(write_image(*back.image), text);
  EXPECT_EQ(read_image("SDSIMG 1\nMEMORY 5000\nEND\n", "p.img").error,
            "p.img:2: MEMORY must be 4096, 8192, 12288 or 16384");
  EXPECT_EQ(read_image("SDSIMG 1\nMEMORY 4096\nBLOCK 07777 2\n1 2\nEND\n", "p.img").error,
            "p.img:4: word at 10000 beyond the memory size");
  EXPECT_EQ(read_image("SDSIMG 1\nBLOCK 0 2\n1\n", "p.img").error, "p.img:3: BLOCK ends early (1 words missing)");
  EXPECT_EQ(read_image("SDSIMG 1\nBLOCK 0 1\n9\nEND\n", "p.img").error, "p.img:3: bad octal word '9'");
}

}  // namespace
}  // namespace sds::loader

namespace sds::loader {
namespace {

// The memo's Appendix D map, rebuilt from its own sizes: the compiled units' ENTRY,
// BASE, SIZE and PROG columns and the header lines come out as printed in 1965.
TEST(Linker, MemoAppendixDMapFromTheMemoSizes) {
  struct Row {
    const char* name;
    Word size;
    Word prog;  // BASE - ENTRY, or 0 for a deck without a BASE
  };
  const Row rows[] = {{"$$$$$$$$", 2227, 1992}, {"INTRKPMC", 465, 361}, {"ACCEL", 151, 128},
                      {"DMATH1", 225, 0},       {"TIMEPLOT", 130, 90},  {"CONPLOT1", 242, 185},
                      {"XYAXES", 196, 172},     {"SETPEN", 93, 64},     {"PENUP", 35, 22},
                      {"PENDOWN", 35, 22}};
  std::vector<ObjectUnit> units;
  for (const Row& r : rows) {
    ObjectUnit u;
    u.name = r.name;
    u.source = "memo";
    u.size = r.size;
    if (r.prog) u.base = r.prog;
    units.push_back(u);
  }
  units[0].common_names = {{"C", 077610}, {"A", 077600}, {"B", 077570}, {"D", 077560}};
  auto r = link(units, {}, LinkOptions{8192, 02730, {}});
  ASSERT_TRUE(r.ok());
  for (const char* line : {"920 CORE\t0000\t17777\t08192\t\n", "COMMON\t17560\t\t00144\t\n",
                           "$$$$$$$$\t02730\t06640\t02227\t01992\n", "INTRKPMC\t07213\t07764\t00465\t00361\n",
                           "ACCEL\t10134\t10334\t00151\t00128\n", "TIMEPLOT\t10724\t11056\t00130\t00090\n",
                           "CONPLOT1\t11126\t11417\t00242\t00185\n", "XYAXES\t11510\t11764\t00196\t00172\n",
                           "SETPEN\t12014\t12114\t00093\t00064\n", "PENUP\t12151\t12177\t00035\t00022\n",
                           "PENDOWN\t12214\t12242\t00035\t00022\n", "77610 C\t77600 A\t77570 B\t77560 D\n"})
    EXPECT_NE(r.map.find(line), std::string::npos) << line << "\n" << r.map;
}

}  // namespace
}  // namespace sds::loader
