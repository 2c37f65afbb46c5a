// object_file.cpp — see object_file.h.
#include "loader/object_file.h"

#include <string_view>

#include "loader/digitek_deck.h"
#include "loader/sds_binary.h"

namespace sds::loader {

void read_object_bytes(const std::vector<std::uint8_t>& bytes, const std::string& path, std::vector<ObjectUnit>& units,
                       std::vector<Diagnostic>& errors) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (looks_like_object(text)) {
    auto r = read_objects(text, path);
    errors.insert(errors.end(), r.errors.begin(), r.errors.end());
    for (auto& u : r.units) units.push_back(std::move(u));
    return;
  }
  if (bytes.size() % 160 != 0) {
    errors.push_back(Diagnostic{path, {}, "neither an object file (SDSREL header) nor a CBN binary card deck", "", ""});
    return;
  }
  if (looks_like_digitek_deck(bytes)) {  // the original FORTRAN compiler's object deck
    auto r = read_digitek_deck(bytes, path);
    errors.insert(errors.end(), r.errors.begin(), r.errors.end());
    for (const auto& du : r.units) {
      auto o = digitek_to_object(du);
      errors.insert(errors.end(), o.errors.begin(), o.errors.end());
      units.push_back(std::move(o.unit));
    }
    return;
  }
  auto d = read_standard_binary(bytes, path);
  if (d.records.empty() && d.errors.empty())
    d.errors.push_back(Diagnostic{path, {}, "neither an object file nor a binary card deck", "", ""});
  errors.insert(errors.end(), d.errors.begin(), d.errors.end());
  for (auto& u : d.units) units.push_back(std::move(u));
}

}  // namespace sds::loader
