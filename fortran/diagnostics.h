// diagnostics.h — located messages shared by every phase of the FORTRAN compiler.
//
//   Diagnostics d("memo.f");
//   d.error({12, 7}, "unknown statement", card_text);
//   d.format() == "memo.f:12:7: error: unknown statement\n      X = = 1\n      ^\n"
//
// The original compiler typed a caret under the offending column and a word (`SYNTAX`,
// fortran2.md §3.1); we keep the caret and spell the reason out, in the form
// file:line:col that editors understand. A program with errors produces no code.
//
// Known inaccuracies: the original stopped at one word per statement; we may report more
// than one error per statement when they are independent.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "emulator/diagnostic.h"

namespace sds::fortran {

using sds::Diagnostic;  // source_line: the card text (columns 1-72) for the caret display
using sds::SourcePos;

class Diagnostics {
 public:
  explicit Diagnostics(std::string file = "<input>") : file_(std::move(file)) {}
  void error(SourcePos pos, std::string message, std::string card = {}) {
    list_.push_back({file_, pos, std::move(message), std::move(card), "error"});
  }
  // Orders the errors from `from` on by position (the phases report in their own order).
  void sort_from(std::size_t from) {
    std::stable_sort(list_.begin() + static_cast<long>(from), list_.end(), [](const Diagnostic& a, const Diagnostic& b) {
      return a.pos.line != b.pos.line ? a.pos.line < b.pos.line : a.pos.col < b.pos.col;
    });
  }
  bool any() const { return !list_.empty(); }
  std::size_t count() const { return list_.size(); }
  const std::vector<Diagnostic>& list() const { return list_; }
  const std::string& file() const { return file_; }
  // "file:line:col: error: message" then the card and a caret line, for every error.
  std::string format() const {
    std::string out;
    for (const Diagnostic& d : list_) out += d.str();
    return out;
  }

 private:
  std::string file_;
  std::vector<Diagnostic> list_;
};

}  // namespace sds::fortran
