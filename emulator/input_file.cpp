// input_file.cpp — see input_file.h.
#include "emulator/input_file.h"

#include <istream>
#include <string>

namespace sds {

const char* input_limit_name(std::uintmax_t limit) {
  return limit == kMaxSourceBytes ? "kMaxSourceBytes" : limit == kMaxDeckBytes ? "kMaxDeckBytes" : "limit";
}

LineRead read_line_limited(std::istream& in, std::string& line, std::size_t max) {
  line.clear();
  std::streambuf* sb = in.rdbuf();
  if (!in.good() || !sb) return LineRead::End;
  for (;;) {
    const int c = sb->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      return line.empty() ? LineRead::End : LineRead::Ok;
    }
    if (c == '\n') return LineRead::Ok;
    if (line.size() >= max) return LineRead::TooLong;
    line.push_back(static_cast<char>(c));
  }
}

bool read_limited(std::istream& in, const std::string& path, std::uintmax_t limit, const char* what,
                  std::string& data, std::string& error) {
  data.clear();
  // In pieces, so that a device without an end (/dev/zero, a pipe) stops at the limit.
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    data.append(buf, static_cast<std::size_t>(in.gcount()));
    if (data.size() > limit) {
      data.clear();
      data.shrink_to_fit();
      error = path + ": " + what + " larger than " + std::to_string(limit) + " bytes (the limit " +
              input_limit_name(limit) + ", docs/LIMITS.md)";
      return false;
    }
  }
  if (in.bad()) {
    error = path + ": cannot read";
    return false;
  }
  return true;
}

}  // namespace sds
