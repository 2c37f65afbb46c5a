// object.cpp — see object.h; the text format is docs/OBJECT-FORMAT.md.
#include "loader/object.h"

#include <charconv>
#include <sstream>

namespace sds::loader {

const Definition* ObjectUnit::find_def(std::string_view n) const {
  for (const Definition& d : defs)
    if (d.name == n) return &d;
  return nullptr;
}

namespace {

char reloc_char(Reloc r) {
  switch (r) {
    case Reloc::None: return '-';
    case Reloc::Relative: return 'R';
    case Reloc::Common: return 'C';
    case Reloc::External: return 'X';
  }
  return '-';
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> f;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (j > i) f.push_back(line.substr(i, j - i));
    i = j;
  }
  return f;
}

bool oct(std::string_view s, Word& v) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 8);
  return ec == std::errc() && p == s.data() + s.size() && v <= kWordMask;
}

}  // namespace

std::string write_object(const ObjectUnit& u) {
  std::ostringstream o;
  o << "SDSREL 1\n";
  o << "UNIT " << (u.name.empty() ? "-" : u.name) << "\n";
  if (!u.source.empty()) o << "SOURCE " << u.source << "\n";
  o << "SIZE " << octal(u.size, 5) << "\n";
  if (u.common) o << "COMMON " << octal(u.common, 5) << "\n";
  if (u.base) o << "BASE " << octal(*u.base, 5) << "\n";
  for (const Definition& d : u.defs)
    o << "DEF " << d.name << ' ' << (d.relocatable ? 'R' : 'A') << ' ' << octal(d.value, 5) << "\n";
  for (const std::string& r : u.refs) o << "REF " << r << "\n";
  for (const CommonName& c : u.common_names) o << "CNAME " << c.name << ' ' << octal(c.address, 6) << "\n";
  for (const ObjectWord& w : u.words) {
    o << "W " << (w.section == Section::Absolute ? 'A' : 'R') << ' ' << octal(w.location, 5) << ' '
      << octal(w.value) << ' ' << reloc_char(w.reloc);
    if (w.reloc == Reloc::External) o << ' ' << w.external;
    o << "\n";
  }
  if (u.start) {
    o << "START " << reloc_char(u.start->reloc) << ' ' << octal(u.start->value, 5);
    if (u.start->reloc == Reloc::External) o << ' ' << u.start->external;
    o << "\n";
  }
  o << "ENDUNIT\n";
  return o.str();
}

bool looks_like_object(std::string_view text) { return text.substr(0, 7) == "SDSREL "; }

ObjectReadResult read_objects(std::string_view text, const std::string& filename) {
  ObjectReadResult res;
  std::optional<ObjectUnit> cur;
  int lineno = 0;
  bool header = false;
  auto fail = [&](const std::string& m) {
    res.errors.push_back(Diagnostic{filename, {lineno, 0}, m, "", ""});
  };
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    auto f = split(line);
    if (f.empty() || f[0].front() == '#') continue;
    const std::string_view key = f[0];
    if (key == "SDSREL") {
      if (f.size() != 2 || f[1] != "1") fail("unsupported object format version");
      header = true;
      continue;
    }
    if (!header) {
      fail("not an object file (no SDSREL header)");
      return res;
    }
    if (key == "UNIT") {
      if (cur) fail("UNIT inside a unit (missing ENDUNIT)");
      cur = ObjectUnit{};
      if (f.size() != 2) { fail("UNIT needs a name or -"); continue; }
      cur->name = f[1] == "-" ? "" : std::string(f[1]);
      cur->source = filename;
      continue;
    }
    if (!cur) { fail("record " + std::string(key) + " outside a UNIT"); continue; }
    Word v = 0;
    if (key == "SOURCE") {
      if (f.size() >= 2) cur->source = std::string(f[1]);
    } else if (key == "SIZE" || key == "COMMON" || key == "BASE") {
      if (f.size() != 2 || !oct(f[1], v)) { fail(std::string(key) + " needs an octal number"); continue; }
      if (key == "SIZE") cur->size = v;
      else if (key == "COMMON") cur->common = v;
      else cur->base = v;
    } else if (key == "DEF") {
      if (f.size() != 4 || (f[2] != "R" && f[2] != "A") || !oct(f[3], v)) { fail("DEF needs NAME R|A octal"); continue; }
      cur->defs.push_back({std::string(f[1]), v, f[2] == "R"});
    } else if (key == "REF") {
      if (f.size() != 2) { fail("REF needs a name"); continue; }
      cur->refs.emplace_back(f[1]);
    } else if (key == "CNAME") {
      if (f.size() != 3 || !oct(f[2], v)) { fail("CNAME needs NAME octal"); continue; }
      cur->common_names.push_back({std::string(f[1]), v});
    } else if (key == "W" || key == "START") {
      const bool is_w = key == "W";
      const std::size_t k = is_w ? 2 : 1;  // index of the first number
      ObjectWord w;
      Word loc = 0;
      if (is_w) {
        if (f.size() < 5 || (f[1] != "A" && f[1] != "R") || !oct(f[2], loc) || loc > kAddrMask ||
            !oct(f[3], v) || f[4].size() != 1) { fail("bad W record"); continue; }
        w.section = f[1] == "A" ? Section::Absolute : Section::Relocatable;
        w.location = loc;
        w.value = v;
      } else {
        if (f.size() < 3 || f[1].size() != 1 || !oct(f[2], v)) { fail("bad START record"); continue; }
      }
      const char rc = is_w ? f[4][0] : f[1][0];
      const std::size_t want = (rc == 'X' ? 1 : 0) + (is_w ? 5 : 3);
      (void)k;
      Reloc r;
      if (rc == '-') r = Reloc::None;
      else if (rc == 'R') r = Reloc::Relative;
      else if (rc == 'C' && is_w) r = Reloc::Common;
      else if (rc == 'X') r = Reloc::External;
      else { fail("bad relocation mark '" + std::string(1, rc) + "'"); continue; }
      if (f.size() != want) { fail("wrong number of fields"); continue; }
      std::string ext = rc == 'X' ? std::string(f.back()) : std::string();
      if (r == Reloc::External) {
        bool known = false;
        for (const auto& ref : cur->refs) known |= ref == ext;
        if (!known) { fail("external " + ext + " used but not declared by REF"); continue; }
      }
      if (is_w) {
        w.reloc = r;
        w.external = ext;
        cur->words.push_back(std::move(w));
      } else {
        cur->start = StartAddress{r, v, ext};
      }
    } else if (key == "ENDUNIT") {
      res.units.push_back(std::move(*cur));
      cur.reset();
    } else {
      fail("unknown record " + std::string(key));
    }
  }
  if (cur) fail("unit " + (cur->name.empty() ? std::string("-") : cur->name) + " has no ENDUNIT");
  if (!header) fail("empty object file");
  return res;
}

}  // namespace sds::loader
