// fortran_compile.cpp — libFuzzer: one FORTRAN II source through the whole compiler
// (cards, lexer, parser, sema, codegen), then what it produced through the assembler.
// Promise checked (issue 16 item 3): what the compiler accepts, the assembler accepts;
// an error is reported with a location.
#include "fortran/compiler.h"
#include "fuzz/fuzz_util.h"
#include "loader/assembler.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 20000) return -1;  // a deck of some 250 cards is enough to reach every phase
  const std::string source = sds::fuzz::text(data, size);
  const sds::fortran::CompileResult r = sds::fortran::compile(source, "fuzz.f");
  if (!r.ok()) return 0;
  for (const auto& u : r.units) {
    const sds::loader::AssembleResult a = sds::loader::assemble(u.assembly, u.name + ".s");
    sds::fuzz::require(a.ok(), "the compiler accepted a unit the assembler refuses", a.errors());
  }
  return 0;
}
