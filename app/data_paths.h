// data_paths.h — where sds920 finds, at run time, what it reads: the data root (laid
// out as the source tree: fortran/runtime/ the run-time's sources, listings/ the memo's
// program, decks and procedures, model/data/, examples/) and ../shared (the original SDS
// software, for timing-probe and bench). Nothing is compiled in.
//
//   set_data_option(opt);             // sds920 --data DIR (main.cpp)
//   data_root() / "listings"          // throws DataError saying where it looked
//   shared_root("timing-probe", "sds-software/decks/fortran", "the Digitek decks")
//                                     // throws DataError saying what is missing
//
// The data root: --data DIR, else $SDS920_DATA, else <the executable's folder>/../share/
// sds920 — an installed tree (`cmake --install build --prefix P`: P/bin/sds920 and
// P/share/sds920), or a build tree, where CMake links build/share/sds920's folders to
// the source tree's. ../shared: --shared DIR, else $SDS920_SHARED, else ../shared beside
// the source tree when the data root is (or links to) a source tree.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace sds::app {

struct DataError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void set_data_option(const std::string& dir);
void set_shared_option(const std::string& dir);

// The data root (found once); throws DataError naming the places it looked.
const std::filesystem::path& data_root();
// ../shared for the command `what`, which needs its folder `needs` (`about` says what
// that is); throws DataError saying what is missing and where it comes from.
std::filesystem::path shared_root(const std::string& what, const std::string& needs, const std::string& about);
// The folder this executable is in.
std::filesystem::path executable_dir();

}  // namespace sds::app
