// data_paths.cpp — see data_paths.h.
#include "app/data_paths.h"

#include <cstdlib>
#include <optional>
#include <system_error>

namespace fs = std::filesystem;

namespace sds::app {
namespace {

std::string g_data_option, g_shared_option;

// A data root holds the run-time's sources and the memo's listings.
bool is_data_root(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p / "fortran" / "runtime", ec) && fs::is_directory(p / "listings" / "procedures", ec);
}

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

}  // namespace

void set_data_option(const std::string& dir) { g_data_option = dir; }
void set_shared_option(const std::string& dir) { g_shared_option = dir; }

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

const fs::path& data_root() {
  static std::optional<fs::path> found;
  if (found) return *found;
  fs::path dir = executable_dir() / ".." / "share" / "sds920";
  std::string how = "beside the executable";
  if (!g_data_option.empty()) dir = g_data_option, how = "--data";
  else if (const std::string e = env("SDS920_DATA"); !e.empty()) dir = e, how = "SDS920_DATA";
  if (!is_data_root(dir))
    throw DataError("sds920: no data in " + dir.lexically_normal().string() + " (" + how +
                    "): it needs fortran/runtime/ and listings/ (installed by `cmake --install`); say where with "
                    "--data DIR or SDS920_DATA=DIR");
  found = fs::absolute(dir).lexically_normal();
  return *found;
}

fs::path shared_root(const std::string& what, const std::string& needs, const std::string& about) {
  fs::path dir;
  std::string how;
  if (!g_shared_option.empty()) dir = g_shared_option, how = "--shared";
  else if (const std::string e = env("SDS920_SHARED"); !e.empty()) dir = e, how = "SDS920_SHARED";
  else {
    // A build tree's data root links into the source tree: ../shared beside it.
    std::error_code ec;
    const fs::path src = fs::canonical(data_root() / "listings", ec).parent_path();
    if (!ec && fs::exists(src / "CMakeLists.txt")) dir = src.parent_path() / "shared", how = "beside the source tree";
  }
  std::error_code ec;
  if (!dir.empty() && fs::exists(dir / needs, ec)) return dir;
  throw DataError("sds920 " + what + ": needs " + needs + " of the project's ../shared folder (" + about + "): " +
                  (dir.empty() ? std::string("none given, and not run from a build tree")
                               : (dir / needs).string() + " is not there (" + how + ")") +
                  ". ../shared is not installed and not in a clone of the project; give its place with --shared "
                  "DIR or SDS920_SHARED=DIR");
}

}  // namespace sds::app
