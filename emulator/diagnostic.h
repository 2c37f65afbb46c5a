// diagnostic.h — one located message with its caret display, for the compiler
// (fortran/diagnostics.h), the assembler (loader/assembler.h) and the linker
// (loader/linker.h: its messages name the unit and have no line).
//
//   Diagnostic d{"demo.s", {3, 9}, "undefined symbol B", "\tLDA\tB", ""};
//   d.str() == "demo.s:3:9: undefined symbol B\n\tLDA\tB\n\t   \t^\n"    (tabs kept)
//   d.severity = "error";  d.str() == "demo.s:3:9: error: undefined symbol B\n..."
//   Diagnostic{"", {}, "nothing to link", "", ""}.str() == "nothing to link\n"
//   Diagnostic{"lib.rel", {12, 0}, "bad word", "", ""}.str() == "lib.rel:12: bad word\n"   (no column)
//   Diagnostic{"s4.bo", {2, 0}, "checksum 0 should be 7", "", "", true}.str() == "s4.bo: card 2: checksum 0 should be 7\n"
//
// The form file:line:col is what editors understand; the line is shown with a caret
// under the column, a tab of the line kept as a tab in front of the caret so that the
// caret sits under the column in a terminal. No line (empty): no display.
//
// Known inaccuracies: none known; columns count characters (a tab is one column).
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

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
  bool card = false;        // pos.line counts the cards of a binary deck (a CBN file), pos.col its columns

  // "file:line:col: [severity: ]message\n<line>\n<caret>\n" (":col" only when known);
  // a deck's card "file: card N[ column C]: message\n"; without a line (a unit's error,
  // the linker's) "file: message\n", without a file either "message\n".
  std::string str() const {
    std::string s;
    if (card && pos.line > 0)
      s = file + (file.empty() ? "" : ": ") + "card " + std::to_string(pos.line) +
          (pos.col > 0 ? " column " + std::to_string(pos.col) : "") + ": ";
    else if (!file.empty())
      s = file + (pos.line > 0 ? ":" + std::to_string(pos.line) + (pos.col > 0 ? ":" + std::to_string(pos.col) : "") : "") + ": ";
    s += (severity.empty() ? "" : severity + ": ") + message + "\n";
    if (!source_line.empty()) s += source_line + "\n" + caret_under(source_line, pos.col) + "\n";
    return s;
  }
  // The message alone, with its location: str() without the caret display's lines.
  std::string headline() const {
    const std::string s = Diagnostic{file, pos, message, "", severity, card}.str();
    return s.substr(0, s.size() - 1);
  }
};

// Diagnostics one after another (each str()), as a command prints them on stderr.
inline std::string format(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const Diagnostic& d : ds) s += d.str();
  return s;
}

inline std::ostream& operator<<(std::ostream& o, const Diagnostic& d) { return o << d.headline(); }

}  // namespace sds
