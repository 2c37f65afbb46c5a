// files.cpp — see files.h.
#include "toolchain/files.h"

#include <cerrno>
#include <cstring>

namespace sds::toolchain {

OutputFile::OutputFile(const std::filesystem::path& path) : path_(path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    error_ = path.string() + ": cannot write (it is a directory)";
    return;
  }
  errno = 0;
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) failed(errno);
}

OutputFile::~OutputFile() { close(); }

void OutputFile::failed(int err) {
  if (error_.empty()) error_ = path_.string() + ": cannot write (" + (err ? std::strerror(err) : "write failed") + ")";
}

bool OutputFile::write(std::string_view data) {
  if (!f_ || !ok()) return false;
  errno = 0;
  if (std::fwrite(data.data(), 1, data.size(), f_) != data.size() || std::fflush(f_) != 0) failed(errno);
  return ok();
}

std::string OutputFile::close() {
  if (f_) {
    errno = 0;
    if (std::fclose(f_) != 0) failed(errno);
    f_ = nullptr;
  }
  return error_;
}

std::string write_file(const std::filesystem::path& path, std::string_view data) {
  OutputFile f(path);
  f.write(data);
  return f.close();
}

}  // namespace sds::toolchain
