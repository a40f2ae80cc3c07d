// Whole files in and out: reading one into a string, writing one so that a reader never sees it
// half-written. Callers word their own errors (each names the file the way its command does), so
// reading reports failure as "nothing" and writing throws an error that carries the errno.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace clogbox {

// The file's bytes exactly (binary: NUL bytes and "\r\n" kept), or nothing when it cannot be
// opened or read to its end (missing, unreadable, a directory).
std::optional<std::string> read_file(const std::string& path);

// A file that could not be written. what() names it; `error` is the errno of the failing call
// (0 when the system gave none), for callers that say why in words of their own.
struct FileWriteError : std::runtime_error {
  FileWriteError(const std::string& message, int error)
      : std::runtime_error(message), error(error) {}
  int error;
};

// Writes `content` to a temporary file beside `path` (path.tmp-<pid>-<n>, unique to this process
// and call, so concurrent writers never share one), closes it and renames it over `path`: readers
// see the old file or the whole new one, never a partial one. On failure nothing is left behind
// (an old file at `path` is untouched) and FileWriteError is thrown.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace clogbox
