// One writer per batch directory: an advisory flock(2) on DIR/clogbox.lock, held for as long as
// a command writes there (`batch`, `reproduce`, `stats` and `plot` when they write into DIR).
// A second process is refused at once, with the pid of the holder. The kernel drops the lock
// when the holder exits, however it exits (kill -9 included), so a stale file never blocks. The
// file holds the holder's pid and command, and is removed when the lock is released normally.
#pragma once

#include <memory>
#include <string>
#include <utility>

namespace clogbox {

// Name of the lock file inside a batch directory.
inline constexpr const char* kLockFileName = "clogbox.lock";

class DirectoryLock;

// Locks the existing directory `dir` for `command` ("batch", "stats", ...). Within one process
// the lock is shared: a second call for the same directory (reproduce running its batch) returns
// the same lock, released when the last handle goes. Throws BatchError (batch_files.h) naming the
// holder's pid when another process holds it (`flag`, if not empty, names where the directory came
// from, e.g.
// "--out"), and std::runtime_error when the lock file cannot be created.
std::shared_ptr<DirectoryLock> lock_directory(const std::string& dir, const std::string& command,
                                              const std::string& flag = "--out");

class DirectoryLock {
 public:
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  ~DirectoryLock();  // removes the lock file, then releases the lock

  const std::string& path() const { return path_; }

 private:
  friend std::shared_ptr<DirectoryLock> lock_directory(const std::string&, const std::string&,
                                                       const std::string&);
  DirectoryLock(std::string path, std::string key, int fd)
      : path_(std::move(path)), key_(std::move(key)), fd_(fd) {}
  std::string path_, key_;
  int fd_ = -1;
};

}  // namespace clogbox
