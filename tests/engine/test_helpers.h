// What many engine tests share: small, fast silos with the paper's rules and materials, a
// scratch path and directory per test and per process, a file's bytes.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "clogbox/config.h"
#include "clogbox/file_io.h"

// 150 grains in a 10 x 25 d silo, a 1 s clog window: real clogs and arches in a second or so.
inline clogbox::Config small_silo(clogbox::Shape shape, double aperture) {
  clogbox::Config c;
  c.shape = shape;
  c.aperture = aperture;
  c.grains = 150;
  c.width = 10;
  c.height = 25;
  c.clog_timeout = 1.0;
  return c;
}

// 60 grains in an 8 x 12 d silo: for tests that run many avalanches (batches, sweeps), where the
// bookkeeping matters more than the physics. The default shape and aperture, seed `seed`.
inline clogbox::Config tiny_silo(double clog_timeout, uint64_t seed) {
  clogbox::Config c;
  c.grains = 60;
  c.width = 8;
  c.height = 12;
  c.clog_timeout = clog_timeout;
  c.seed = seed;
  return c;
}

// A file's bytes; empty when it cannot be read, so the test fails on what it expected of them.
inline std::string slurp(const std::string& path) { return clogbox::read_file(path).value_or(""); }

// A path in the system's temporary directory, per process as well as per test: test runners may
// run tests (and builds) side by side. Nothing is created or removed.
inline std::string temp_path(const std::string& prefix, const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("clogbox-" + prefix + "-" + name + "-" + std::to_string(::getpid())))
      .string();
}

// An empty directory of this test's (at temp_path(prefix, name)), removed with all it holds when
// the test ends.
struct ScratchDir {
  ScratchDir(const std::string& prefix, const std::string& name) : path(temp_path(prefix, name)) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() { std::filesystem::remove_all(path); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string operator/(const std::string& leaf) const { return path + "/" + leaf; }
  std::string path;
};
