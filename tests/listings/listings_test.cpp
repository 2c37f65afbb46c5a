// listings_test.cpp — card layout, labels and allocation of the memo's program in listings/.
//
//   read_deck(listings/main.f) -> 1 unit "$$$$$$$$", no layout errors; every label it uses
//   is defined; its externals in order of first reference are the memo's SUBPROGRAMS
//   REQUIRED list; its locals, allocated as the compiler does (fortran2.md §5.1-5.2), sit
//   at the memo's PROGRAM ALLOCATION addresses (CS at 00022 ... YFIRST at 00341).
//
// The expected tables are the memo's (App. D, OCR'd) with the readings of listings/NOTES.md
// applied (part M); everything else is computed by parsing the card text.
//
// Known inaccuracies: the number of compiler temporaries (8) is taken from the memo's
// allocation (CS at 00022 = 10 externals + 8), not derived; the assembly check verifies
// mnemonics and layout, not semantics (the listings' .s files are assembled for real by
// the reproduction once the loader is in).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "card_source.h"
#include "emulator/isa.h"
#include "emulator/machine.h"
#include "emulator/operator.h"

namespace fs = std::filesystem;
using namespace sds::listings_test;

namespace {

const fs::path kListings = fs::path(SDS_SOURCE_DIR) / "listings";

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

const std::set<std::string> kIdents = {"X", "T1", "T2", "T3", "VS", "R"};

Deck load(const std::string& name) {
  fs::path p = kListings / name;
  EXPECT_TRUE(fs::exists(p)) << p;
  return read_deck(slurp(p), name, kIdents);
}

std::vector<std::string> fortran_files() {
  std::vector<std::string> v;
  for (auto& e : fs::directory_iterator(kListings))
    if (e.path().extension() == ".f") v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

std::string octal(int v) {
  char b[16];
  std::snprintf(b, sizeof b, "%05o", v);
  return b;
}

bool is_integer_name(const std::string& n) { return n[0] >= 'I' && n[0] <= 'N'; }

// Library routines of the SDS FORTRAN II library that the program may call (fortran2.md §3.8).
const std::set<std::string> kLibrary = {"SQRT", "ABS", "IABS", "FLOAT", "EXP", "ALOG"};

}  // namespace

// ---------------------------------------------------------------------------------------
// The parser itself: it must find the faults it is meant to find.

TEST(CardReader, FindsLayoutFaults) {
  std::string src = std::string("      X=1.\n") +
                    "  1A  Y=2.\n" +                                  // label not numeric
                    "      Z=3.+\n" +
                    "     2 4.\n" +                                   // continuation 2 after none
                    "   10 W=1." + std::string(62, ' ') + "Q=2\n" +  // Q=2 in columns 73-75
                    "      w=1.\n" +                                  // lower case
                    "      END\n";
  Deck d = read_deck(src, "bad.f", kIdents);
  ASSERT_EQ(d.errors.size(), 4u) << ::testing::PrintToString(d.errors);
  EXPECT_NE(d.errors[0].find("bad.f:2: label field '1A'"), std::string::npos);
  EXPECT_NE(d.errors[1].find("bad.f:4: continuation mark '2' out of sequence"), std::string::npos);
  EXPECT_NE(d.errors[2].find("bad.f:5: columns 73-80 'Q=2'"), std::string::npos);
  EXPECT_NE(d.errors[3].find("bad.f:6: column 7: character 'w'"), std::string::npos);
}

TEST(CardReader, FindsLabelFaults) {
  std::string src =
      "      GO TO 20\n"
      "   10 TYPE 30,X\n"
      "   30 CONTINUE\n"
      "      IF(X) 10,10\n"
      "      END\n";
  Deck d = read_deck(src, "lab.f", kIdents);
  ASSERT_TRUE(d.errors.empty());
  std::vector<std::string> errs;
  auto refs = label_references(d.units[0], errs);
  ASSERT_EQ(errs.size(), 1u);  // the IF has two labels, not three
  EXPECT_NE(errs[0].find("lab.f:4: IF with 2 labels"), std::string::npos);
  ASSERT_EQ(refs.size(), 4u);
  EXPECT_EQ(refs[0].label, "20");
  EXPECT_EQ(refs[1].kind, RefKind::Format);
  EXPECT_EQ(refs[1].label, "30");
}

TEST(CardReader, FormatRecords) {
  auto r = format_records("F12.6/6F12.6/11I5");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].size(), 1u);
  EXPECT_EQ(r[1].size(), 6u);
  ASSERT_EQ(r[2].size(), 11u);
  EXPECT_EQ(r[2][0], std::make_pair('I', 5));
}

// ---------------------------------------------------------------------------------------
// Every listing.

TEST(Listings, CardLayoutOfEveryFortranListing) {
  auto files = fortran_files();
  ASSERT_GE(files.size(), 9u);
  for (auto& f : files) {
    Deck d = load(f);
    EXPECT_TRUE(d.errors.empty()) << f << ":\n" << ::testing::PrintToString(d.errors);
    EXPECT_EQ(d.units.size(), 1u) << f << ": one program unit per file (one compilation)";
  }
}

TEST(Listings, EveryLabelDefinedAndOfTheRightKind) {
  for (auto& f : fortran_files()) {
    Deck d = load(f);
    for (const Unit& u : d.units) {
      std::map<std::string, const Statement*> defined;
      for (const Statement& s : u.statements) {
        if (s.label.empty()) continue;
        EXPECT_FALSE(defined.count(s.label)) << f << ":" << s.line << ": label " << s.label
                                             << " defined twice";
        defined[s.label] = &s;
      }
      std::vector<std::string> errs;
      auto refs = label_references(u, errs);
      EXPECT_TRUE(errs.empty()) << ::testing::PrintToString(errs);
      for (auto& r : refs) {
        auto it = defined.find(r.label);
        ASSERT_NE(it, defined.end()) << f << ":" << r.line << ": label " << r.label
                                     << " is not defined";
        bool is_format = it->second->kind == Kind::Format;
        if (r.kind == RefKind::Format) {
          EXPECT_TRUE(is_format) << f << ":" << r.line << ": " << r.label << " is not a FORMAT";
        } else {
          EXPECT_FALSE(is_format) << f << ":" << r.line << ": control passes to FORMAT " << r.label;
        }
        if (r.kind == RefKind::DoEnd) {
          EXPECT_GT(it->second->line, r.line) << f << ": DO range ends before the DO";
        }
      }
    }
  }
}

// The memo's MAP OF MAIN PROGRAM: named (compiled) units, and the SYMBOL units without
// names (225 words = DMATH1, 67 = DACON; fortran2.md §5.7).
TEST(Listings, UnitNamesAreTheMemosMap) {
  std::set<std::string> units;
  std::map<std::string, std::vector<NameUse>> uses;
  std::map<std::string, std::set<std::string>> arrays;
  for (auto& f : fortran_files()) {
    Deck d = load(f);
    for (const Unit& u : d.units) {
      EXPECT_TRUE(units.insert(u.name).second) << u.name << " twice";
      uses[u.name] = names_in_order(u);
      for (auto& [n, c] : dimensions(u)) arrays[u.name].insert(n);
    }
  }
  EXPECT_EQ(units, (std::set<std::string>{"$$$$$$$$", "INTRKPMC", "ACCEL", "TIMEPLOT",
                                          "CONPLOT1", "XYAXES", "SETPEN", "PENUP", "PENDOWN"}));
  // Entry points of the SYMBOL units.
  std::set<std::string> entries = units;
  for (auto& e : fs::directory_iterator(kListings)) {
    if (e.path().extension() != ".s") continue;
    std::istringstream in(slurp(e.path()));
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream w(line);
      std::string a, b, c;
      if (line.empty() || line[0] == '*' || line[0] != ' ') continue;
      w >> a >> c;
      if (a == "DEF") {
        std::stringstream list(c);
        while (std::getline(list, b, ',')) entries.insert(b);
      }
    }
  }
  EXPECT_TRUE(entries.count("DMATH1") && entries.count("FMATH1") && entries.count("DACON"));
  // Every external any unit calls is one of the listings or a library routine.
  for (auto& [unit, list] : uses)
    for (auto& n : list)
      if (n.call || (n.paren && !arrays[unit].count(n.name))) {
        EXPECT_TRUE(entries.count(n.name) || kLibrary.count(n.name))
            << unit << " calls " << n.name << ", which no listing defines";
      }
}

// ---------------------------------------------------------------------------------------
// The main program against the memo's compiler output (App. D).

namespace {

struct MainFacts {
  Unit unit;
  std::vector<std::string> externals;  // order of first reference
  std::vector<std::pair<std::string, int>> locals;  // name, relative address
};

MainFacts analyse_main() {
  Deck d = load("main.f");
  MainFacts m;
  m.unit = d.units.at(0);
  std::set<std::string> dim, common;
  for (auto& [n, c] : dimensions(m.unit)) dim.insert(n);
  for (auto& n : common_names(m.unit)) common.insert(n);
  for (auto& e : equivalences(m.unit))
    if (common.count(e.array)) common.insert(e.name);
  auto uses = names_in_order(m.unit);
  std::vector<std::string> ints, reals;
  for (auto& n : uses) {
    bool external = n.call || (n.paren && !dim.count(n.name));
    if (external) {
      if (std::find(m.externals.begin(), m.externals.end(), n.name) == m.externals.end())
        m.externals.push_back(n.name);
      continue;
    }
    if (dim.count(n.name) || common.count(n.name)) continue;
    auto& group = is_integer_name(n.name) ? ints : reals;
    if (std::find(group.begin(), group.end(), n.name) == group.end()) group.push_back(n.name);
  }
  // fortran2.md §5.1: transfer vector (one word per external), 8 temporaries, arrays in
  // DIMENSION order, integer scalars, real scalars (2 words), each in first-use order.
  int at = static_cast<int>(m.externals.size()) + 8;
  for (auto& [n, c] : dimensions(m.unit)) {
    if (common.count(n)) continue;
    m.locals.push_back({n, at});
    at += c * (is_integer_name(n) ? 1 : 2);
  }
  for (auto& n : ints) m.locals.push_back({n, at++});
  for (auto& n : reals) {
    m.locals.push_back({n, at});
    at += 2;
  }
  return m;
}

}  // namespace

TEST(MainProgram, SubprogramsRequiredInTheMemosOrder) {
  // memo App. D "SUBPROGRAMS REQUIRED" (INTRKPHC read INTRKPMC, NOTES.md M4).
  auto m = analyse_main();
  EXPECT_EQ(m.externals,
            (std::vector<std::string>{"DMATH1", "PENUP", "DACON", "XYAXES", "INTRKPMC", "SQRT",
                                      "ABS", "SETPEN", "PENDOWN", "TIMEPLOT"}));
}

TEST(MainProgram, ProgramAllocationIsTheMemos) {
  // memo App. D "PROGRAM ALLOCATION", octal relative addresses; readings of NOTES.md M1-M3:
  // 00164 NN -> MN, 00165 H -> N, 00173 NN -> MM, 00223 YOHL -> YOML.
  const std::vector<std::pair<std::string, int>> memo = {
      {"CS", 0022},     {"CSM", 0060},    {"SC", 0116},     {"I", 0146},      {"K1", 0147},
      {"K2", 0150},     {"K3", 0151},     {"K4", 0152},     {"K5", 0153},     {"MO", 0154},
      {"NUM", 0155},    {"NC", 0156},     {"N1", 0157},     {"N2", 0160},     {"J1", 0161},
      {"J", 0162},      {"JJ", 0163},     {"MN", 0164},     {"N", 0165},      {"M", 0166},
      {"JB", 0167},     {"JC", 0170},     {"JD", 0171},     {"NN", 0172},     {"MM", 0173},
      {"NL", 0174},     {"L", 0175},      {"IJ", 0176},     {"L1", 0177},     {"L2", 0200},
      {"NO", 0201},     {"IK", 0202},     {"AD", 0203},     {"AB", 0205},     {"AC", 0207},
      {"PNB", 0211},    {"CYB", 0213},    {"CYC", 0215},    {"CYD", 0217},    {"W", 0221},
      {"YOML", 0223},   {"VREC", 0225},   {"XK1", 0227},    {"XK2", 0231},    {"XK4", 0233},
      {"XK5", 0235},    {"H1", 0237},     {"XA", 0241},     {"YA", 0243},     {"T", 0245},
      {"F", 0247},      {"PB1", 0251},    {"PC1", 0253},    {"YCINT", 0255},  {"YS", 0257},
      {"XMOLD", 0261},  {"TOLD", 0263},   {"PERIOD", 0265}, {"XMDEL", 0267},  {"WDEL", 0271},
      {"PD1", 0273},    {"PDM", 0275},    {"F2", 0277},     {"TDEL", 0301},   {"XMNEW", 0303},
      {"TNEW", 0305},   {"PMEAN", 0307},  {"DP", 0311},     {"WMEAN", 0313},  {"XM", 0315},
      {"P", 0317},      {"PDIF", 0321},   {"GHP", 0323},    {"SFC", 0325},    {"AX", 0327},
      {"BX", 0331},     {"XSCALE", 0333}, {"YSCALE", 0335}, {"XFIRST", 0337}, {"YFIRST", 0341},
  };
  auto m = analyse_main();
  ASSERT_EQ(m.locals.size(), memo.size());
  for (size_t i = 0; i < memo.size(); ++i) {
    EXPECT_EQ(m.locals[i].first, memo[i].first) << "at " << octal(memo[i].second);
    EXPECT_EQ(octal(m.locals[i].second), octal(memo[i].second)) << memo[i].first;
  }
  // The data area ends after YFIRST: 0343 words; with PROG = 1992 and the 8-word header
  // this is the memo's DEC SIZE 2227 of $$$$$$$$.
  EXPECT_EQ(1992 + 8 + (m.locals.back().second + 2), 2227);
}

TEST(MainProgram, CommonAllocationIsTheMemos) {
  // memo App. D "COMMON ALLOCATION" (CO read C0, NOTES.md A5); the same EQUIVALENCE list
  // stands in ACCEL, so both units must give these addresses.
  const std::map<std::string, int> memo = {
      {"C", 077610},     {"A", 077600},     {"B", 077570},     {"D", 077560},
      {"PB", 077610},    {"PC", 077612},    {"PD", 077614},    {"VB", 077616},
      {"VC", 077620},    {"VD", 077622},    {"X", 077624},     {"Y", 077626},
      {"Z", 077632},     {"PBREF", 077636}, {"YEXH", 077644},  {"YINIT", 077646},
      {"PBINIT", 077650}, {"PDEL1", 077652}, {"PCINT", 077654}, {"PATM", 077656},
      {"G1", 077660},    {"G2", 077662},    {"G3", 077664},    {"G4", 077666},
      {"G5", 077670},    {"H", 077672},     {"F1", 077674},    {"TAMB", 077676},
      {"FRICT", 077700}, {"PDMAX", 077702}, {"PINL", 077716},  {"PDEL", 077720},
      {"B0", 077722},    {"C0", 077724},    {"D0", 077726},    {"Y0", 077730},
      {"Y00", 077732},   {"YB", 077734},    {"YC", 077736},    {"YD", 077740},
      {"PD01", 077742},  {"WK", 077744},
  };
  for (const char* file : {"main.f", "accel.f", "intrkpmc.f"}) {
    Deck d = load(file);
    const Unit& u = d.units.at(0);
    std::map<std::string, int> size;
    for (auto& [n, c] : dimensions(u)) size[n] = c;
    // COMMON from the top of memory down: the first name gets the highest block.
    std::map<std::string, int> addr;
    int top = 077777 + 1;
    for (auto& n : common_names(u)) {
      int words = (size.count(n) ? size[n] : 1) * 2;
      top -= words;
      addr[n] = top;
    }
    for (auto& e : equivalences(u))
      if (addr.count(e.array)) addr[e.name] = addr[e.array] + 2 * (e.element - 1);
    int checked = 0;
    for (auto& [n, a] : addr) {
      auto it = memo.find(n);
      ASSERT_NE(it, memo.end()) << file << ": " << n << " is not in the memo's table";
      EXPECT_EQ(octal(a), octal(it->second)) << file << ": " << n;
      ++checked;
    }
    // main: C, A, B, D and 38 names; ACCEL: COMMON C only, 39; INTRKPMC: C, A, B, D, 4 names.
    const std::map<std::string, int> want = {{"main.f", 42}, {"accel.f", 39}, {"intrkpmc.f", 8}};
    EXPECT_EQ(checked, want.at(file)) << file;
    if (std::string(file) != "accel.f") {
      EXPECT_EQ(top, 077560) << file << ": COMMON is 77560-77777, 144 words";
    }
  }
}

// ---------------------------------------------------------------------------------------
// Assembly listings: layout and mnemonics from the one ISA table.

TEST(Listings, AssemblyUsesOnlyTheIsaTableAndDirectives) {
  const std::set<std::string> directives = {"IDENT", "AORG", "ORG", "EQU", "CEQU", "COMMON",
                                            "BSS", "DATA", "BCD", "POPD", "DEF", "REF", "END"};
  int files = 0;
  for (auto& e : fs::directory_iterator(kListings)) {
    if (e.path().extension() != ".s") continue;
    ++files;
    std::string name = e.path().filename().string();
    std::istringstream in(slurp(e.path()));
    std::string line;
    std::set<std::string> pops, labels;
    int n = 0, idents = 0, ends = 0;
    while (std::getline(in, line)) {
      ++n;
      if (line.empty() || line[0] == '*') continue;
      EXPECT_LE(line.size(), 80u) << name << ":" << n;
      std::istringstream w(line);
      std::string label, op;
      if (line[0] != ' ') {
        w >> label;
        EXPECT_TRUE(std::isalpha(static_cast<unsigned char>(label[0]))) << name << ":" << n;
        EXPECT_LE(label.size(), 8u) << name << ":" << n;
        EXPECT_TRUE(labels.insert(label).second) << name << ":" << n << ": " << label << " twice";
      }
      w >> op;
      ASSERT_FALSE(op.empty()) << name << ":" << n << ": no opcode";
      std::string base = op.back() == '*' ? op.substr(0, op.size() - 1) : op;
      if (base == "POPD") pops.insert(label);
      if (base == "IDENT") ++idents;
      if (base == "END") ++ends;
      bool known = directives.count(base) || pops.count(base) || sds::isa::find(base) != nullptr;
      EXPECT_TRUE(known) << name << ":" << n << ": '" << op << "' is neither an ISA mnemonic "
                         << "(emulator/isa.h) nor a directive nor a POPD name";
    }
    EXPECT_EQ(idents, 1) << name;
    EXPECT_EQ(ends, 1) << name;
  }
  EXPECT_EQ(files, 2);  // DMATH1 and DACON, the memo's two SYMBOL units
}

// ---------------------------------------------------------------------------------------
// Data decks: read with the listing's own FORMAT statements.

namespace {

std::string format_of(const Unit& u, const std::string& label) {
  for (const Statement& s : u.statements)
    if (s.label == label && s.kind == Kind::Format) {
      std::string q = s.squeezed;
      return q.substr(7, q.size() - 8);  // between FORMAT( and )
    }
  return "";
}

// Reads cards with FORMAT records; every field must be blank or a number of its type.
std::vector<double> read_with(const std::vector<std::string>& cards, size_t first,
                              const std::vector<std::vector<std::pair<char, int>>>& recs,
                              std::vector<std::string>& errs, const std::string& file) {
  std::vector<double> vals;
  for (size_t r = 0; r < recs.size(); ++r) {
    if (first + r >= cards.size()) {
      errs.push_back(file + ": deck ends at record " + std::to_string(r + 1));
      break;
    }
    std::string card = cards[first + r];
    size_t col = 0;
    for (auto [code, w] : recs[r]) {
      std::string field = col < card.size() ? card.substr(col, w) : "";
      col += w;
      if (code == 'X') continue;
      std::string t;
      for (char c : field)
        if (c != ' ') t += c;
      bool ok = !t.empty() && t.find_first_not_of("+-.0123456789") == std::string::npos &&
                (code != 'I' || t.find('.') == std::string::npos);
      if (!ok) {
        errs.push_back(file + ":" + std::to_string(first + r + 1) + ": column " +
                       std::to_string(col - w + 1) + ": '" + field + "' is not a " + code +
                       " field");
        vals.push_back(0);
      } else {
        vals.push_back(std::stod(t));
      }
    }
    if (card.size() > col && card.find_first_not_of(' ', col) != std::string::npos)
      errs.push_back(file + ":" + std::to_string(first + r + 1) + ": text after the last field");
  }
  return vals;
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::vector<std::string> v;
  std::istringstream in(slurp(p));
  std::string l;
  while (std::getline(in, l)) v.push_back(l);
  return v;
}

}  // namespace

TEST(DataDecks, AppendixEDeckReadsWithStatement105) {
  Unit mainu = load("main.f").units.at(0);
  auto f505 = format_records(format_of(mainu, "505"));
  auto f500 = format_records(format_of(mainu, "500"));
  ASSERT_EQ(f505.size(), 9u);  // 8 records of the memo's deck + the counters (11I5)
  ASSERT_EQ(f500.size(), 2u);
  // The values the transcript types in its "1/" dump (memo App. E), W = 23.57 (NOTES A3).
  const std::vector<double> typed = {60.0,   3.27,  4.48, 300.0, 19.7,   14.12, 14.7,  1.4,
                                     1.4,    1.33,  1.4,  1.35,  .00005, 70.0,  293.0, 200.0,
                                     1500.0, 0.0,   0.0,  0.0,   0.0,    0.0,   7.4315, 63.455,
                                     9.621,  6.257, 5.921, 0.0,  23.57,  5.25,  6912.0};
  for (const char* deck : {"appendix-e.dat", "appendix-e-w237.dat"}) {
    auto cards = lines_of(kListings / "data" / deck);
    ASSERT_EQ(cards.size(), f505.size()) << deck;
    std::vector<std::string> errs;
    auto v = read_with(cards, 0, f505, errs, deck);
    EXPECT_TRUE(errs.empty()) << ::testing::PrintToString(errs);
    ASSERT_EQ(v.size(), 31u + 4u + 11u);
    for (size_t i = 0; i < typed.size(); ++i) {
      double want = (std::string(deck) == "appendix-e-w237.dat" && i == 28) ? 23.7 : typed[i];
      EXPECT_DOUBLE_EQ(v[i], want) << deck << " item " << i + 1;
    }
    EXPECT_DOUBLE_EQ(v[31], .00433);  // XK1 .. XK5 of the memo's card 8
    EXPECT_DOUBLE_EQ(v[34], 4.43);
    EXPECT_GE(v[35 + 5], 1.0);  // MO: an output mode 1-4
    EXPECT_LE(v[35 + 5], 4.0);
    for (int k = 0; k < 5; ++k) {  // K1..K5 index C(1..11)
      EXPECT_GE(v[35 + k], 1.0);
      EXPECT_LE(v[35 + k], 11.0);
    }
  }
  auto cs = lines_of(kListings / "data" / "scale-factors.dat");
  std::vector<std::string> errs;
  auto s = read_with(cs, 0, f500, errs, "scale-factors.dat");
  EXPECT_TRUE(errs.empty()) << ::testing::PrintToString(errs);
  ASSERT_EQ(s.size(), 15u);
  for (double x : s) EXPECT_GT(x, 0.0);  // SC(I)=C(I)*.5/CS(I) divides by every CS(1..12)
  // Figure E7: 200 psi per inch for PD, with SC = 0.1 per inch of paper (DA-CONVERTER.md).
  EXPECT_DOUBLE_EQ(s[2] / 5.0, 200.0);
}

TEST(DataDecks, UnmonitoredTapesFollowTheTapeReadStatements) {
  Unit mainu = load("main.f").units.at(0);
  auto f500 = format_records(format_of(mainu, "500"));
  auto f505 = format_records(format_of(mainu, "505"));
  auto f518 = format_records(format_of(mainu, "518"));
  auto f521 = format_records(format_of(mainu, "521"));
  for (auto [tape, mo] : {std::pair{"unmonitored-mo3.ptp", 3}, std::pair{"unmonitored-mo4.ptp", 4}}) {
    auto recs = lines_of(kListings / "data" / tape);
    std::vector<std::string> errs;
    read_with(recs, 0, f500, errs, tape);
    auto p = read_with(recs, f500.size(), f505, errs, tape);
    ASSERT_EQ(p.size(), 46u);
    EXPECT_EQ(p[40], mo) << tape;
    double num = p[41], nc = p[42];
    EXPECT_GT(num, 0) << tape;
    EXPECT_LE(nc, num) << tape;
    // Then change records: NL,NUM,NC (518), NL times L,C(L) (521), as statements 238-239
    // read them. FORTRAN II's DO runs once even for NL = 0, so NL must be at least 1.
    size_t at = f500.size() + f505.size();
    int changes = 0;
    while (at < recs.size()) {
      auto h = read_with(recs, at, f518, errs, tape);
      ++at;
      ASSERT_GE(h[0], 1) << tape << ":" << at << ": NL = 0 would still read one record";
      for (int k = 0; k < static_cast<int>(h[0]); ++k, ++at) {
        auto lc = read_with(recs, at, f521, errs, tape);
        EXPECT_GE(lc[0], 1);
        EXPECT_LE(lc[0], 60);  // L indexes C(60)
      }
      ++changes;
    }
    EXPECT_TRUE(errs.empty()) << ::testing::PrintToString(errs);
    EXPECT_GE(changes, 1) << tape;
  }
}

TEST(Procedures, PlainStepFilesExist) {
  for (const char* f : {"odp-start.txt", "idp-start.txt"}) {
    auto lines = lines_of(kListings / "procedures" / f);
    EXPECT_GT(lines.size(), 10u) << f;
  }
  // The IDP procedure keys in what the transcript shows, e.g. "3,150.," and "40,".
  std::string idp = slurp(kListings / "procedures" / "idp-start.txt");
  for (const char* keys : {"3,150.,", "8,3.27,", "40,", "40,725.1699,", "42,3.27,", "8,.30,"})
    EXPECT_NE(idp.find(keys), std::string::npos) << keys;
}

TEST(Procedures, OdpStartParsesAsAnOperatorProcedure) {
  // docs/OPERATOR.md: the file is read by the operator tool without an error.
  std::ostringstream out, err;
  sds::Machine m(out, err);
  sds::Operator op(m, out);
  EXPECT_EQ(op.load((kListings / "procedures" / "odp-start.op").string()), "");
}
