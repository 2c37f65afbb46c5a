// files.h — output files that are complete or reported: a full disk, /dev/full, a
// directory or an unwritable path gives a message and false, never a truncated file
// taken for success.
//
//   if (std::string e = write_file("map.txt", map); !e.empty()) { std::cerr << e; return 1; }
//   // e == "map.txt: cannot write (No space left on device)"
//
//   OutputFile csv("cycles.csv");          // streamed: each line is in the file as written
//   if (!csv.ok()) ... csv.error()
//   csv.write("cycle,rpm\n");  ...  std::string e = csv.close();
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace sds::toolchain {

// Writes `data` to `path` (replacing it); "" or "path: cannot write (reason)".
std::string write_file(const std::filesystem::path& path, std::string_view data);

// A file written piece by piece and flushed after each piece, so that what was written
// survives an interruption; the first failure is kept.
class OutputFile {
 public:
  explicit OutputFile(const std::filesystem::path& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  bool write(std::string_view data);
  // Closes the file; "" or the first failure.
  std::string close();

 private:
  void failed(int err);
  std::filesystem::path path_;
  std::FILE* f_ = nullptr;
  std::string error_;
};

}  // namespace sds::toolchain
