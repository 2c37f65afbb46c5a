// object_file.h — the units of any object file the loader reads, told apart by content:
// our object text (SDSREL), the original Digitek compiler's object deck, or an SDS
// standard binary card deck (CBN).
//
//   std::vector<ObjectUnit> units;  std::vector<Diagnostic> errors;
//   read_object_bytes(bytes_of("flib_corrected"), "flib_corrected", units, errors);  // 55 units
//   read_object_bytes(bytes_of("demo.rel"), "demo.rel", units, errors);              // 1 unit
//
// Known inaccuracies: a file that is not one of our text formats is taken for a CBN deck
// (a multiple of 160 bytes); nothing else is recognised.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "emulator/diagnostic.h"
#include "loader/object.h"

namespace sds::loader {

// Appends the file's units to `units` and its errors (each at its file, line or card) to `errors`.
void read_object_bytes(const std::vector<std::uint8_t>& bytes, const std::string& path, std::vector<ObjectUnit>& units,
                       std::vector<Diagnostic>& errors);

}  // namespace sds::loader
