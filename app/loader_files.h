// loader_files.h — file helpers shared by the asm/link/disasm/run subcommands: read a
// file whole, tell our text formats from SIMH CBN card decks, parse "8k" and octal.
//
//   read_units("flib_corrected", units, errors)   // a CBN deck: 55 library units
//   read_units("demo.rel", units, errors)         // our object text: its units
//   parse_memory("8k") == 8192;  parse_octal("02730") == 02730
//
// Known inaccuracies: a file is a CBN deck when it is not one of our text formats;
// nothing else is recognised.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "loader/digitek_deck.h"
#include "emulator/text.h"
#include "loader/object.h"
#include "loader/sds_binary.h"
#include "toolchain/files.h"
#include "emulator/input_file.h"

namespace sds::app {

inline std::optional<std::vector<std::uint8_t>> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string data, error;
  if (!read_limited(in, path, kMaxDeckBytes, "object file, deck or image", data, error)) {
    std::cerr << error << "\n";
    return std::nullopt;
  }
  return std::vector<std::uint8_t>(data.begin(), data.end());
}

// Writes a whole output file; on failure (a full disk, /dev/full, a directory, a path
// that cannot be created) prints "PATH: cannot write (reason)" and returns false.
inline bool write_output(const std::string& path, std::string_view data) {
  const std::string e = toolchain::write_file(path, data);
  if (!e.empty()) std::cerr << e << "\n";
  return e.empty();
}
inline bool write_bytes(const std::string& path, const void* data, std::size_t n) {
  return write_output(path, std::string_view(static_cast<const char*>(data), n));
}

// Our object text, an SDS standard binary deck or the Digitek FORTRAN compiler's object
// deck; errors are appended (at their file's line or card).
inline void read_units(const std::string& path, std::vector<loader::ObjectUnit>& units,
                       std::vector<Diagnostic>& errors) {
  auto bytes = read_bytes(path);
  if (!bytes) {
    errors.push_back(Diagnostic{path, {}, "cannot open", "", ""});
    return;
  }
  const std::string_view text(reinterpret_cast<const char*>(bytes->data()), bytes->size());
  if (loader::looks_like_object(text)) {
    auto r = loader::read_objects(text, path);
    errors.insert(errors.end(), r.errors.begin(), r.errors.end());
    for (auto& u : r.units) units.push_back(std::move(u));
    return;
  }
  if (bytes->size() % 160 != 0) {
    errors.push_back(Diagnostic{path, {}, "neither an object file (SDSREL header) nor a CBN binary card deck", "", ""});
    return;
  }
  if (loader::looks_like_digitek_deck(*bytes)) {  // the original FORTRAN compiler's object deck
    auto r = loader::read_digitek_deck(*bytes, path);
    errors.insert(errors.end(), r.errors.begin(), r.errors.end());
    for (const auto& du : r.units) {
      auto o = loader::digitek_to_object(du);
      errors.insert(errors.end(), o.errors.begin(), o.errors.end());
      units.push_back(std::move(o.unit));
    }
    return;
  }
  auto d = loader::read_standard_binary(*bytes, path);
  if (d.records.empty() && d.errors.empty())
    d.errors.push_back(Diagnostic{path, {}, "neither an object file nor a binary card deck", "", ""});
  errors.insert(errors.end(), d.errors.begin(), d.errors.end());
  for (auto& u : d.units) units.push_back(std::move(u));
}

// A library: a file, or every regular file of a directory in name order.
inline void read_library(const std::string& path, std::vector<loader::ObjectUnit>& units,
                         std::vector<Diagnostic>& errors) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(path, ec))
      if (e.is_regular_file()) files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) read_units(f, units, errors);
    return;
  }
  read_units(path, units, errors);
}

inline std::optional<std::size_t> parse_memory(std::string s) {
  if (s.empty()) return std::nullopt;
  std::size_t mult = 1;
  if (s.back() == 'k' || s.back() == 'K') mult = 1024, s.pop_back();
  try {
    std::size_t pos = 0;
    unsigned long v = std::stoul(s, &pos, 10);
    if (pos != s.size()) return std::nullopt;
    v *= mult;
    if (v != 4096 && v != 8192 && v != 12288 && v != 16384) return std::nullopt;
    return v;
  } catch (...) {
    return std::nullopt;
  }
}

inline std::optional<Word> parse_octal(const std::string& s) {
  const auto v = text::parse_octal(s);
  if (!v || *v > kAddrMask) return std::nullopt;
  return static_cast<Word>(*v);
}

}  // namespace sds::app
