// test_util.h — helpers for the loader tests: assemble-or-fail, read a shared file.
#pragma once

#include <gtest/gtest.h>
#include "tests/common/shared.h"

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "loader/assembler.h"

namespace sds::loader::test {

inline ObjectUnit must_assemble(const std::string& src, const std::string& name = "t.s") {
  auto r = assemble(src, name);
  EXPECT_TRUE(r.ok()) << r.errors();
  return r.ok() ? *r.unit : ObjectUnit{};
}

// The words of the unit's relocatable section, by location (absent = 0).
inline std::vector<Word> rel_words(const ObjectUnit& u) {
  std::vector<Word> w(u.size, 0);
  for (const auto& ow : u.words)
    if (ow.section == Section::Relocatable && ow.location < w.size()) w[ow.location] = ow.value;
  return w;
}

inline std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::string shared(const std::string& rel) { return sds::test::shared_path(rel); }

}  // namespace sds::loader::test
