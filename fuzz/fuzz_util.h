// fuzz_util.h — what the libFuzzer targets share: the input as text or bytes, and the
// check that turns a broken promise of the toolchain into a crash libFuzzer records.
//
//   extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
//     const std::string text = sds::fuzz::text(data, size);
//     auto r = sds::loader::assemble(text, "fuzz.s");
//     sds::fuzz::require(r.ok() || !r.diagnostics.empty(), "an error without a message", text);
//     return 0;
//   }
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace sds::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

inline std::vector<std::uint8_t> bytes(const std::uint8_t* data, std::size_t size) {
  return std::vector<std::uint8_t>(data, data + size);
}

// A promise of the toolchain (not a sanitizer's): print why and abort, so that libFuzzer
// keeps the input as a crash.
inline void require(bool ok, const char* promise, const std::string& detail = {}) {
  if (ok) return;
  std::fprintf(stderr, "broken promise: %s\n%s\n", promise, detail.c_str());
  std::abort();
}

// Lines a script may carry into a fuzz run: none that reaches outside the run's own
// directory (a path with '/' or '..'), so that a random `attach` cannot touch the host.
inline bool safe_line(const std::string& line) {
  return line.find('/') == std::string::npos && line.find("..") == std::string::npos &&
         line.find('~') == std::string::npos && line.find('$') == std::string::npos;
}

}  // namespace sds::fuzz
