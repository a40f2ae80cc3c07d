// Reading and atomically writing whole files (clogbox/file_io.h).
#include "clogbox/file_io.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace clogbox {

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string text;
  char buffer[1 << 16];
  // read() sets badbit on a read error (a directory opens but cannot be read); `in << rdbuf()`
  // would swallow it and give the bytes so far as if they were the whole file.
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
    text.append(buffer, static_cast<size_t>(in.gcount()));
  if (in.bad()) return std::nullopt;
  return text;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  static std::atomic<unsigned> calls{0};
  const std::string tmp =
      path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(calls++);
  errno = 0;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();  // flushes; a full disk may only show here
    if (!out) {
      const int error = errno;  // before remove(), which sets its own
      std::remove(tmp.c_str());
      throw FileWriteError(tmp + ": cannot write", error);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    throw FileWriteError(path + ": cannot rename " + tmp + " over it: " + std::strerror(error),
                         error);
  }
}

}  // namespace clogbox
