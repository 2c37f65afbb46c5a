// locate.cpp — see locate.h.
#include "toolchain/locate.h"

#include <memory>

#include "fortran/runtime_abi.h"

namespace sds::toolchain {
namespace {

// The compiler's label of statement n: ZZLn (fortran/codegen.cpp).
bool statement_label(const std::string& name) {
  return name.size() > 3 && name.compare(0, 3, "ZZL") == 0 && name.find_first_not_of("0123456789", 3) == std::string::npos;
}

std::string plus(const std::string& what, Word offset) {
  return offset ? what + " + " + std::to_string(offset) : what;
}

}  // namespace

std::string locate(const loader::LinkResult& l, Word p) {
  for (const loader::PlacedUnit& u : l.units) {
    if (!u.size || p < u.origin || p >= u.origin + u.size) continue;
    // The main program is $$$$$$$$ in the map, as the original loader names it; a message says MAIN.
    const std::string name = u.name.empty() ? "(unnamed unit)" : u.name == fortran::abi::kMainName ? "MAIN" : u.name;
    // The nearest statement label at or before p, else the nearest label of any kind.
    const std::string* stmt = nullptr;
    const std::string* any = nullptr;
    Word stmt_at = 0, any_at = 0;
    for (const auto& [label, at] : u.labels) {
      if (at > p || at < u.origin) continue;
      if (statement_label(label) && (!stmt || at > stmt_at)) stmt = &label, stmt_at = at;
      if (label.compare(0, 2, "ZZ") != 0 && (!any || at > any_at)) any = &label, any_at = at;
    }
    if (stmt) return name + ", " + plus("statement " + stmt->substr(3), p - stmt_at);
    if (any) return name + ", " + plus(*any, p - any_at);
    return plus(name, p - u.origin);
  }
  if (l.common_size && p >= l.common_base) return "COMMON";
  if (!l.units.empty() && p >= l.first_free) return "ERASABLE (free memory after the program)";
  return "low memory (the run-time's cells, POP vector)";
}

std::function<std::string(Word)> locator(const loader::LinkResult& l) {
  auto copy = std::make_shared<loader::LinkResult>();
  copy->units = l.units;
  copy->common_base = l.common_base;
  copy->common_size = l.common_size;
  copy->first_free = l.first_free;
  return [copy](Word p) { return locate(*copy, p); };
}

}  // namespace sds::toolchain
