// assembler.cpp — libFuzzer: one SYMBOL-style source through the assembler; what it
// accepts must write an object that reads back and links alone (issue 16 item 3: `asm`
// refuses what `link` would refuse, unresolved externals and
// the placement of its relocatable words aside).
#include "fuzz/fuzz_util.h"
#include "loader/assembler.h"
#include "loader/linker.h"
#include "loader/object.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 20000) return -1;
  const std::string source = sds::fuzz::text(data, size);
  const sds::loader::AssembleResult a = sds::loader::assemble(source, "fuzz.s");
  if (!a.ok()) {
    sds::fuzz::require(!a.diagnostics.empty(), "an assembly refused without a message");
    return 0;
  }
  const std::string object = sds::loader::write_object(*a.unit);
  const sds::loader::ObjectReadResult back = sds::loader::read_objects(object, "fuzz.o");
  sds::fuzz::require(back.errors.empty() && back.units.size() == 1, "the assembler wrote an object it cannot read",
                     back.errors.empty() ? object : back.errors.front().str());
  // Linked alone into the largest memory: an external nobody defines, or relocatable
  // words that do not fit above the unit's own absolute ones, are the link's to refuse.
  sds::loader::LinkOptions opt;
  opt.memory_words = 16384;
  const sds::loader::LinkResult l = sds::loader::link(back.units, {}, opt);
  for (const auto& d : l.diagnostics)
    sds::fuzz::require(d.message.rfind("undefined external", 0) == 0 || d.message.rfind("memory overflow", 0) == 0,
                       "link refuses what asm accepted", d.message + "\n" + source);
  return 0;
}
