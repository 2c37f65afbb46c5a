// runtime_abi.h — the one interface between compiled FORTRAN code and the run-time.
//
//   abi::find_pop("FLA")->code      == 0131     // generated code declares `FLA POPD 0131`
//   abi::kSysStop                   == 0203     // `STOP` compiles to `BRM* 0203`
//   abi::sys_routine_name(0214)     == "214SYS" // the library deck that fills slot 0214
//   abi::kArgFloatFlag              == 01000000 // argument-table word flag for a REAL actual
//
// Both the compiler (fortran/*.cpp) and the run-time library author (fortran/runtime/*.s,
// fortran/float39.h) read the POP numbers, the transfer-vector slots and the low-memory
// cells from here and nowhere else. The run-time's assembly source cannot include a C++
// header, so `pop_declarations()` renders the POPD lines that both sides paste or
// generate (the compiler emits them at the top of every unit), and a test checks the
// run-time's .s files against this table once they exist.
//
// Sources: ../shared/reference/fortran2.md §4.3 (POP assignments, identical in RT63 and
// in the 1965-66 run-time's POP vector), §3.6 and §5.5 (transfer vector 0200-0244 and
// low-memory cells), §5.3 (argument table). Names are RT63's (XSD, FSD, ... DPM).
//
// Known inaccuracies: the roles of slots 0160, 0224, 0231, 0232 are unknown (§11 #9) and
// are listed without a statement; the free POP codes (0102, 0103, ...) are left out
// because compiled code never uses them.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "emulator/pause.h"

namespace sds::fortran::abi {

// ---------------------------------------------------------------------------------------
// Programmed operators (POP code = 0100 + 6-bit op; the handler is entered through the
// POP vector word at the same address, 0100-0157). fortran2.md §4.3.

struct Pop {
  std::string_view name;    // RT63 mnemonic
  std::uint32_t code;       // 0100..0177
  bool real_operand;        // the handler doubles X (2-word elements), §4.3 entry mechanics
  std::string_view meaning;
};

// clang-format off
inline constexpr auto kPops = std::to_array<Pop>({
  {"XSD", 0100, false, "set up fixed dummy argument (callee): slot <- next actual address"},
  {"FSD", 0101, true,  "set up floating dummy argument (callee)"},
  {"XST", 0104, false, "fix A:B (truncate) and store integer"},
  {"FST", 0105, true,  "float A and store real"},
  {"STD", 0107, true,  "store A:B as a real (low word at the lower address)"},
  {"DOX", 0110, false, "DO increment-and-test, fixed (non-unit step); next word = address of the index"},
  {"DOF", 0111, true,  "DO increment-and-test, floating"},
  {"AGX", 0112, false, "assigned GO TO through an integer variable"},
  {"AGF", 0113, true,  "assigned GO TO through a real variable"},
  {"XFA", 0114, false, "first actual argument, fixed"},
  {"FFA", 0115, true,  "first actual argument, floating"},
  {"XNA", 0116, false, "next actual argument, fixed"},
  {"FNA", 0117, true,  "next actual argument, floating"},
  {"XIO", 0120, false, "I/O list item, fixed"},
  {"FIO", 0121, true,  "I/O list item, floating"},
  {"LTF", 0122, false, "load integer, float it into A:B"},
  {"LTX", 0123, true,  "load real, fix it into A"},
  {"LDP", 0125, true,  "load real into A:B"},
  {"FTA", 0126, false, "float memory integer, then floating add"},
  {"FLA", 0131, true,  "floating add"},
  {"FTS", 0132, false, "float memory integer, then floating subtract"},
  {"FLS", 0135, true,  "floating subtract"},
  {"FTM", 0136, false, "float memory integer, then floating multiply"},
  {"XMP", 0140, false, "integer multiply (low 24 bits kept)"},
  {"FLM", 0141, true,  "floating multiply"},
  {"FTD", 0142, false, "float memory integer, then floating divide"},
  {"XDV", 0144, false, "integer divide (truncating)"},
  {"FLD", 0145, true,  "floating divide"},
  {"FLN", 0147, true,  "floating negate A:B"},
  {"ALX", 0150, false, "ASSIGN label (next word) to integer variable"},
  {"ALF", 0151, true,  "ASSIGN label (next word) to real variable"},
  {"DPS", 0153, false, "double-length fixed subtract (conversions)"},
  {"DPA", 0154, false, "double-length fixed add (conversions)"},
  {"DPM", 0155, false, "double-length fixed multiply (conversions)"},
});
// clang-format on

constexpr const Pop* find_pop(std::string_view name) {
  for (const Pop& p : kPops)
    if (p.name == name) return &p;
  return nullptr;
}
constexpr const Pop* pop_by_code(std::uint32_t code) {
  for (const Pop& p : kPops)
    if (p.code == code) return &p;
  return nullptr;
}

// "XSD      POPD 0100\n..." — one line per POP, in code order, for an assembly unit.
inline std::string pop_declarations() {
  std::string s;
  for (const Pop& p : kPops) {
    std::string name(p.name);
    name.resize(8, ' ');
    char oct[8];
    unsigned v = p.code;
    int n = 0;
    char rev[8];
    do { rev[n++] = static_cast<char>('0' + (v & 7)); v >>= 3; } while (v);
    int k = 0;
    oct[k++] = '0';
    while (n) oct[k++] = rev[--n];
    oct[k] = 0;
    s += name + " POPD " + oct + "\n";
  }
  return s;
}

// ---------------------------------------------------------------------------------------
// The SYS transfer vector (fortran2.md §3.6, §5.5): compiled code calls `BRM* 0nnn`; the
// loader stores `BRU entry` of library deck `nnnSYS` into slot 0nnn (0 when not loaded).
// Arguments: a preceding `LDA` (sense light/switch number, computed GO TO index, tape
// unit), and for I/O statements the word after the BRM* holding the FORMAT address.

inline constexpr std::uint32_t kSysVectorFirst = 0200;
inline constexpr std::uint32_t kSysVectorLast = 0244;

inline constexpr std::uint32_t kSys160 = 0160;        // unknown role (§11 #9)
inline constexpr std::uint32_t kSysPrologue = 0201;   // subprogram prologue: read pointer 016 <- 071
inline constexpr std::uint32_t kSysArgCheck = 0202;   // all actuals consumed? else ERR ARGN
inline constexpr std::uint32_t kSysStop = 0203;       // STOP, END: *STOP*, HLT, RUN -> location 1
inline constexpr std::uint32_t kSysIfSenseSwitch = 0204;  // A = n (1..4); then BRU n1; BRU n2
inline constexpr std::uint32_t kSysIfSenseLight = 0205;   // A = n (1..24); tests and turns off
inline constexpr std::uint32_t kSysComputedGoTo = 0206;   // A = index; next word count, then BRUs
inline constexpr std::uint32_t kSysAccept = 0207;         // typewriter keyboard (unit 01)
inline constexpr std::uint32_t kSysAcceptTape = 0210;     // paper-tape reader (unit 04)
inline constexpr std::uint32_t kSysPrint = 0211;          // line printer (unit 60)
inline constexpr std::uint32_t kSysPunch = 0212;          // card punch (unit 46)
inline constexpr std::uint32_t kSysPunchTape = 0213;      // paper-tape punch (unit 44)
inline constexpr std::uint32_t kSysType = 0214;           // typewriter (unit 41)
inline constexpr std::uint32_t kSysRewind = 0215;         // A = tape unit
inline constexpr std::uint32_t kSysRead = 0216;           // card reader (unit 06)
inline constexpr std::uint32_t kSysReadTape = 0217;       // magnetic tape, binary
inline constexpr std::uint32_t kSysReadInputTape = 0220;  // magnetic tape, BCD; A = unit
inline constexpr std::uint32_t kSysWriteTape = 0221;      // magnetic tape, binary
inline constexpr std::uint32_t kSysWriteOutputTape = 0222;  // magnetic tape, BCD; A = unit
inline constexpr std::uint32_t kSysEndOfList = 0223;      // end of any I/O list (ERR EIOL)
inline constexpr std::uint32_t kSys224 = 0224;            // unknown role
inline constexpr std::uint32_t kSysBackspace = 0225;      // A = tape unit
inline constexpr std::uint32_t kSysEndFile = 0226;        // A = tape unit
inline constexpr std::uint32_t kSysSenseLight = 0227;     // A = n (0 = all off, 1..24 on)
inline constexpr std::uint32_t kSysPower = 0230;          // x**y = EXP(y*ALOG(x)); FFA x; FNA y
inline constexpr std::uint32_t kSys231 = 0231;            // unknown role
inline constexpr std::uint32_t kSys232 = 0232;            // unknown role
inline constexpr std::uint32_t kSysArrayItem = 0233;      // whole array in a list: FFA/XFA a; XNA =n
inline constexpr std::uint32_t kSysLineInput = 0234;      // keyboard/tape line input (internal)
inline constexpr std::uint32_t kSysFormatScan = 0235;     // FORMAT scanner (internal)
inline constexpr std::uint32_t kSysDecimalInput = 0236;   // decimal-to-binary input (internal)
inline constexpr std::uint32_t kSysLineOutput = 0240;     // typewriter/punch line output (internal)

// "214SYS": the library's name for the deck serving slot `slot` (§1 finding 2).
inline std::string sys_routine_name(std::uint32_t slot) {
  std::string s;
  s += static_cast<char>('0' + ((slot >> 6) & 7));
  s += static_cast<char>('0' + ((slot >> 3) & 7));
  s += static_cast<char>('0' + (slot & 7));
  return s + "SYS";
}

// ---------------------------------------------------------------------------------------
// Low-memory cells of the resident run-time (fortran2.md §5.5).

inline constexpr std::uint32_t kPopLink = 0;          // POP / BRM link word
inline constexpr std::uint32_t kRestart = 1;          // BRU SYSINI
inline constexpr std::uint32_t kArgWritePtr = 015;    // argument table write pointer
inline constexpr std::uint32_t kArgReadPtr = 016;     // argument table read pointer
inline constexpr std::uint32_t kOverflowFlag = 017;   // floating overflow indicator
inline constexpr std::uint32_t kConstZero = 023;
inline constexpr std::uint32_t kConstOne = 024;       // compiled DO loops use `ADD 024`
inline constexpr std::uint32_t kConstSignBit = 025;
inline constexpr std::uint32_t kConstAllOnes = 026;
inline constexpr std::uint32_t kConstAddrMask = 027;  // 037777
inline constexpr std::uint32_t kArgTableBase = 071;
inline constexpr std::uint32_t kArgTableSize = 072;
inline constexpr std::uint32_t kSenseLights = 075;    // software sense lights, light n = bit 2^(n-1)
inline constexpr std::uint32_t kConstOneB = 076;
inline constexpr std::uint32_t kConstTagBit = 077;    // 020000000
inline constexpr std::uint32_t kPopVectorFirst = 0100;
inline constexpr std::uint32_t kPopVectorLast = 0157;
inline constexpr std::uint32_t kMessageTyper = 0401;  // BRM 0401 + 4-character word: ERR xxxx

// PAUSE n compiles to HLT followed by NOP n (codegen; fortran2.md §3.7). The machine's
// operator recognises it with the one definition in emulator/pause.h.
using sds::is_pause;
using sds::pause_number;

// Argument-table word: the actual's address, plus this flag when it is REAL (§5.3).
inline constexpr std::uint32_t kArgFloatFlag = 01000000;
// Word 1 of a dummy slot: the address with the index tag, for subscripted dummies (§5.3).
inline constexpr std::uint32_t kIndexTag = 020000000;

// COMMON as the compiler writes it: addresses downward from here (§5.2).
inline constexpr std::uint32_t kCommonTop = 077777;

// Unit header (§5.1): link-word type codes in the top bits, and the main program's name.
inline constexpr std::uint32_t kUnitMain = 04;
inline constexpr std::uint32_t kUnitSubprogram = 02;
inline constexpr std::string_view kMainName = "$$$$$$$$";
inline constexpr int kHeaderWords = 8;  // link, name x2, BASE, temps, arrays, ints, reals

}  // namespace sds::fortran::abi
