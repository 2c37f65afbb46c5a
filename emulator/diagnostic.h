// diagnostic.h — one located message with its caret display, for the compiler
// (fortran/diagnostics.h), the assembler (loader/assembler.h) and the linker
// (loader/linker.h: its messages name the unit and have no line).
//
//   Diagnostic d{"demo.s", {3, 9}, "undefined symbol B", "\tLDA\tB", ""};
//   d.str() == "demo.s:3:9: undefined symbol B\n\tLDA\tB\n\t   \t^\n"    (tabs kept)
//   d.severity = "error";  d.str() == "demo.s:3:9: error: undefined symbol B\n..."
//   Diagnostic{"", {}, "nothing to link", "", ""}.str() == "nothing to link\n"
//
// The form file:line:col is what editors understand; the line is shown with a caret
// under the column, a tab of the line kept as a tab in front of the caret so that the
// caret sits under the column in a terminal. No line (empty): no display.
//
// Known inaccuracies: none known; columns count characters (a tab is one column).
#pragma once

#include <string>
#include <string_view>

namespace sds {

struct SourcePos {
  int line = 0;  // 1-based line (card) in the source file
  int col = 0;   // 1-based column
};

// The caret line for column `col` (1-based) of `line`.
inline std::string caret_under(std::string_view line, int col) {
  std::string pad;
  for (int i = 0; i + 1 < col && static_cast<std::size_t>(i) < line.size(); ++i)
    pad += line[static_cast<std::size_t>(i)] == '\t' ? '\t' : ' ';
  while (static_cast<int>(pad.size()) + 1 < col) pad += ' ';
  return pad + "^";
}

struct Diagnostic {
  std::string file;
  SourcePos pos;
  std::string message;
  std::string source_line;  // the line or card as written (for the caret display)
  std::string severity;     // "error" (the compiler's), or empty (the assembler's)

  // "file:line:col: [severity: ]message\n<line>\n<caret>\n"; without a line (a unit's
  // error, the linker's) "file: message\n", without a file either "message\n".
  std::string str() const {
    std::string s;
    if (!file.empty()) s = file + (pos.line > 0 ? ":" + std::to_string(pos.line) + ":" + std::to_string(pos.col) : "") + ": ";
    s += (severity.empty() ? "" : severity + ": ") + message + "\n";
    if (!source_line.empty()) s += source_line + "\n" + caret_under(source_line, pos.col) + "\n";
    return s;
  }
};

}  // namespace sds
