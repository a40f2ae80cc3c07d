#include "clogbox/dir_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "clogbox/batch_files.h"

namespace clogbox {

namespace {

std::mutex g_mutex;
// The locks this process holds, by canonical directory.
std::map<std::string, std::weak_ptr<DirectoryLock>>& held() {
  static std::map<std::string, std::weak_ptr<DirectoryLock>> m;
  return m;
}

// What the holder wrote into the lock file: "<pid> <command>\n". The holder writes it right after
// taking the lock, so an empty file is read again for a moment.
std::string holder_of(int fd) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    char buf[256];
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    if (n > 0) {
      std::string text(buf, static_cast<size_t>(n));
      while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
      const auto space = text.find(' ');
      const std::string pid = text.substr(0, space);
      const std::string command = space == std::string::npos ? "" : text.substr(space + 1);
      return "pid " + pid + (command.empty() ? "" : ", clogbox " + command);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "pid unknown";
}

}  // namespace

std::shared_ptr<DirectoryLock> lock_directory(const std::string& dir, const std::string& command,
                                              const std::string& flag) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path canonical = fs::canonical(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot lock the directory: " + ec.message());
  const std::string key = canonical.string();
  std::lock_guard<std::mutex> guard(g_mutex);
  if (auto it = held().find(key); it != held().end())
    if (auto lock = it->second.lock()) return lock;

  const std::string path = (canonical / kLockFileName).string();
  // The file is removed when a lock is released: a lock taken on a file that was removed (or
  // replaced) in between is no lock at all, so check the path still names the locked file.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw std::runtime_error(path + ": cannot create the lock file: " + std::strerror(errno));
    int rc;
    do {
      rc = ::flock(fd, LOCK_EX | LOCK_NB);
    } while (rc != 0 && errno == EINTR);
    if (rc != 0) {
      const int err = errno;
      if (err == EWOULDBLOCK) {
        const std::string holder = holder_of(fd);
        ::close(fd);
        throw BatchError((flag.empty() ? "" : flag + ": ") + dir +
                         " is in use by another clogbox process (" + holder + ", lock file " +
                         path + "); wait for it to finish or stop it");
      }
      ::close(fd);
      throw std::runtime_error(path + ": cannot lock: " + std::strerror(err));
    }
    struct stat locked {
    }, named{};
    if (::fstat(fd, &locked) != 0 || ::stat(path.c_str(), &named) != 0 ||
        locked.st_dev != named.st_dev || locked.st_ino != named.st_ino) {
      ::close(fd);
      continue;
    }
    const std::string text = std::to_string(::getpid()) + " " + command + "\n";
    if (::ftruncate(fd, 0) != 0 ||
        ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
      const int err = errno;
      ::unlink(path.c_str());
      ::close(fd);
      throw std::runtime_error(path + ": cannot write the lock file: " + std::strerror(err));
    }
    std::shared_ptr<DirectoryLock> lock(new DirectoryLock(path, key, fd));
    held()[key] = lock;
    return lock;
  }
  throw std::runtime_error(path + ": cannot lock: the lock file keeps changing");
}

DirectoryLock::~DirectoryLock() {
  {
    std::lock_guard<std::mutex> guard(g_mutex);
    if (auto it = held().find(key_); it != held().end() && it->second.expired()) held().erase(it);
  }
  // Removed while still locked: a process waiting on the old file sees it is gone and retries.
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace clogbox
