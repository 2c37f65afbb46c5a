// locate.h — where an address is in a linked program, in the user's terms: the unit and
// the FORTRAN statement (the compiler's ZZLn label for statement n) or the nearest
// label, from the link result. Machine::set_locator takes it, so that a limit or a stop
// says where the program was.
//
//   LinkResult l = build_program({"loop.f"}, "fortran/runtime");
//   locate(l, 00413)      == "MAIN, statement 1"         // the statement's first word
//   locate(l, 00415)      == "MAIN, statement 1 + 2"     // two words into it
//   locate(l, 00004)      == "low memory (the run-time's cells, POP vector)"
//   m.set_locator(locator(l));
//
// Known inaccuracies: a statement without a label has no mark in the object code, so an
// address in it is given from the labelled statement before it; a unit with no labels
// before the address is given as UNIT + offset.
#pragma once

#include <functional>
#include <string>

#include "emulator/word.h"
#include "loader/linker.h"

namespace sds::toolchain {

std::string locate(const loader::LinkResult& l, Word p);
// A copy of what locate() needs, for Machine::set_locator.
std::function<std::string(Word)> locator(const loader::LinkResult& l);

}  // namespace sds::toolchain
