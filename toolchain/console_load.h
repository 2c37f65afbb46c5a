// console_load.h — the console's `load FILE` command: the loader's images and tapes put
// into the machine through its console. It joins the loader and the console, so it sits
// in the toolchain layer (sds_toolchain), above both.
//
//   Console con(cpu, std::cout, std::cerr);
//   add_load_command(con);
//   con.execute("load prog.img");   // memory written, P = the image's start address
//   con.execute("go");              // runs it
//
// FILE is an image (`SDSIMG`, docs/OBJECT-FORMAT.md §3), a bootstrap paper tape (.ptp,
// sds920.md §9.2, like SIMH's `load` of a bootstrap tape) or a self-loading card deck
// that `link --deck` punched (§5).
//
// Known inaccuracies: SIMH's `load` accepts only tapes; images are our own addition.
#pragma once

#include <string>

#include "emulator/console.h"
#include "loader/image.h"

namespace sds::loader {

void add_load_command(Console& console);
// Reads an image, a .ptp tape or a self-loading deck; error text is "file: message".
ImageReadResult read_image_file(const std::string& path, std::size_t memory_for_tape);

}  // namespace sds::loader
