// cards.cpp — phase 1 of the FORTRAN compiler: card images to statements and units.
//
//   read_cards("   10 FORMAT(I5)\n      END\n", d).units[0].statements[0].label == 10
//
// Known inaccuracies: as cards.h (non-digit label fields are errors; blank cards ignored).
#include "fortran/cards.h"

#include <cctype>

namespace sds::fortran {

namespace {

// Columns 1-72 of one source line: tabs in the label field jump to column 7, later tabs
// to the next multiple of 8 (as a terminal would print them).
std::string expand_card(std::string_view raw) {
  std::string out;
  for (char c : raw) {
    if (c == '\r') continue;
    if (c == '\t') {
      std::size_t to = out.size() < 6 ? 6 : (out.size() / 8 + 1) * 8;
      out.append(to - out.size(), ' ');
    } else {
      out += c;
    }
  }
  if (out.size() > 72) out.resize(72);
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

bool is_end_statement(const Statement& st) {
  std::string s;
  for (char c : st.text)
    if (c != ' ') s += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s == "END";
}

}  // namespace

std::string Statement::card_of(SourcePos p) const {
  for (const auto& [line, text] : cards)
    if (line == p.line) return text;
  return card;
}

Deck read_cards(std::string_view source, Diagnostics& diags) {
  Deck deck;
  UnitCards unit;
  Statement* open = nullptr;  // statement being continued
  int lineno = 0;
  auto finish_unit = [&] {
    deck.units.push_back(std::move(unit));
    unit = UnitCards{};
    open = nullptr;
  };
  std::size_t start = 0;
  while (start < source.size()) {
    std::size_t nl = source.find('\n', start);
    if (nl == std::string_view::npos) nl = source.size();
    std::string card = expand_card(source.substr(start, nl - start));
    start = nl + 1;
    ++lineno;
    bool blank = card.find_first_not_of(' ') == std::string::npos;
    if (blank && unit.cards.empty()) continue;  // blank cards between units
    unit.cards.push_back({lineno, card});
    if (blank) continue;
    char c1 = card[0];
    if (c1 == 'C' || c1 == 'c' || c1 == '*') continue;  // comment card
    std::string field = card.substr(0, std::min<std::size_t>(5, card.size()));
    char c6 = card.size() > 5 ? card[5] : ' ';
    std::string body = card.size() > 6 ? card.substr(6) : std::string{};
    if (c6 != ' ' && c6 != '0') {  // continuation
      if (field.find_first_not_of(' ') != std::string::npos)
        diags.error({lineno, 1}, "a continuation card has no statement number", card);
      if (!open) {
        diags.error({lineno, 6}, "continuation card without a statement to continue", card);
        continue;
      }
      if (static_cast<int>(open->cards.size()) > kMaxContinuationCards) {
        if (static_cast<int>(open->cards.size()) == kMaxContinuationCards + 1)
          diags.error({lineno, 6},
                      "more than " + std::to_string(kMaxContinuationCards) +
                          " continuation cards in one statement (the original compiler's limit: it types OVERFLOW)",
                      card);
        open->cards.push_back({lineno, card});
        continue;
      }
      for (std::size_t i = 0; i < body.size(); ++i) {
        open->text += body[i];
        open->pos.push_back({lineno, static_cast<int>(i + 7)});
      }
      open->cards.push_back({lineno, card});
      continue;
    }
    Statement st;
    st.line = lineno;
    st.card = card;
    st.cards.push_back({lineno, card});
    bool bad = false;
    for (std::size_t i = 0; i < field.size(); ++i) {
      char c = field[i];
      if (c == ' ') continue;
      if (!std::isdigit(static_cast<unsigned char>(c))) {
        diags.error({lineno, static_cast<int>(i + 1)},
                    "statement number field (columns 1-5) holds a non-digit", card);
        bad = true;
        break;
      }
      if (st.label == 0) st.label_pos = {lineno, static_cast<int>(i + 1)};
      st.label = st.label * 10 + (c - '0');
    }
    if (!bad && st.label == 0 && field.find('0') != std::string::npos)
      diags.error(st.label_pos.line ? st.label_pos : SourcePos{lineno, 1}, "statement number 0", card);
    for (std::size_t i = 0; i < body.size(); ++i) {
      st.text += body[i];
      st.pos.push_back({lineno, static_cast<int>(i + 7)});
    }
    unit.statements.push_back(std::move(st));
    open = &unit.statements.back();
    // END closes the unit as soon as it is seen (END has no continuation in practice).
    if (is_end_statement(*open)) {
      unit.has_end = true;
      finish_unit();
    }
  }
  if (!unit.cards.empty()) {
    bool any_statement = !unit.statements.empty();
    if (any_statement) {
      const Card& last = unit.cards.back();
      diags.error({last.line, 7}, "the program unit ends without an END statement", last.text);
    }
    if (any_statement) deck.units.push_back(std::move(unit));
  }
  return deck;
}

Squeezed squeeze(const Statement& st) {
  Squeezed q;
  for (std::size_t i = 0; i < st.text.size(); ++i) {
    char c = st.text[i];
    if (c == ' ') continue;
    q.s += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    q.pos.push_back(st.pos[i]);
  }
  return q;
}

}  // namespace sds::fortran
