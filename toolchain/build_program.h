// build_program.h — the toolchain in one call: FORTRAN and SYMBOL sources compiled,
// assembled and linked with the run-time into an image, and that image put into a
// Machine.
//
//   loader::LinkResult l = build_program({"hello.f"}, "fortran/runtime");   // 8K 920
//   Machine m(std::cout, std::cerr);
//   load_program(l, m);            // memory written, P = the image's start
//
// FORTRAN units go through the compiler (fortran/compiler.h), .s files through the
// assembler, then the run-time: the resident units of the run-time folder (stmt io fmt
// conv fp math, and every math*.s with absolute words, such as 230SYS) always, the other
// math*.s and lib*.s decks as a library searched for what the program calls. Used by `sds920 go`
// (toolchain/go.h) and by the reproduction (listings/).
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

#include "emulator/machine.h"
#include "loader/linker.h"

namespace sds::toolchain {

// Throws std::runtime_error carrying the located diagnostics of the first unit that fails.
// .f files are compiled, .s files assembled, anything else read as an object file or a
// binary card deck (loader/object.h, sds_binary.h, digitek_deck.h).
std::vector<loader::ObjectUnit> object_units(const std::vector<std::filesystem::path>& sources);

// Units already compiled or assembled, linked with the run-time of runtime_dir as
// build_program does (the original loader's layout); `library` is searched as well.
loader::LinkResult link_with_runtime(std::vector<loader::ObjectUnit> units, std::vector<loader::ObjectUnit> library,
                                     const std::filesystem::path& runtime_dir, std::size_t memory_words = 8192);

// object_units() and link_with_runtime() in one call.
loader::LinkResult build_program(const std::vector<std::filesystem::path>& sources,
                                 const std::filesystem::path& runtime_dir, std::size_t memory_words = 8192);

// The linked image into the machine's core memory; P = its start. The memory keeps the
// size it has (a Machine has 16K words until `set cpu 8k` or memory().resize()).
void load_program(const loader::LinkResult& l, Machine& m);

}  // namespace sds::toolchain
