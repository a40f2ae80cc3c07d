// Reading whole files and writing them atomically (clogbox/file_io.h).
#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "clogbox/file_io.h"
#include "test_helpers.h"

using namespace clogbox;
namespace fs = std::filesystem;

namespace {

// The names in a directory, in the order it lists them.
std::vector<std::string> names_in(const ScratchDir& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir.path))
    out.push_back(e.path().filename().string());
  return out;
}

}  // namespace

TEST(FileIo, ReadingAMissingFileGivesNothing) {
  ScratchDir dir("file-io", "missing");
  EXPECT_FALSE(read_file(dir.path + "/no-such-file"));
  EXPECT_FALSE(read_file(dir.path + "/no/such/dir/file"));
}

TEST(FileIo, ReadingADirectoryGivesNothing) {
  // It opens as a stream but cannot be read: not the same as an empty file.
  ScratchDir dir("file-io", "directory");
  EXPECT_FALSE(read_file(dir.path));
}

TEST(FileIo, ReadsEveryByteOfABinaryFile) {
  ScratchDir dir("file-io", "binary");
  std::string bytes("a\0b\r\n\0\xff", 7);
  for (int i = 0; i < 20000; ++i) bytes += static_cast<char>(i * 7919 % 256);  // past one buffer
  const std::string path = dir.path + "/data.bin";
  std::ofstream(path, std::ios::binary) << bytes;
  const std::optional<std::string> text = read_file(path);
  ASSERT_TRUE(text);
  EXPECT_EQ(text->size(), bytes.size());
  EXPECT_EQ(*text, bytes);
}

TEST(FileIo, ReadingAnEmptyFileGivesAnEmptyString) {
  ScratchDir dir("file-io", "empty");
  const std::string path = dir.path + "/empty";
  std::ofstream{path};
  const std::optional<std::string> text = read_file(path);
  ASSERT_TRUE(text);
  EXPECT_EQ(*text, "");
}

TEST(FileIo, AtomicWriteReplacesTheWholeFileAndLeavesNoTemporary) {
  ScratchDir dir("file-io", "replace");
  const std::string path = dir.path + "/summary.csv";
  write_file_atomically(path, "old content that is longer than the new\n");
  EXPECT_EQ(read_file(path), "old content that is longer than the new\n");
  write_file_atomically(path, std::string("new\0content\n", 12));
  EXPECT_EQ(read_file(path), std::string("new\0content\n", 12));
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"summary.csv"});
}

TEST(FileIo, AtomicWriteIntoAMissingDirectoryThrowsNamingThePathAndLeavesNothing) {
  ScratchDir dir("file-io", "no-dir");
  const std::string path = dir.path + "/no/such/dir/x.csv";
  try {
    write_file_atomically(path, "y");
    FAIL() << "no error writing " << path;
  } catch (const FileWriteError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_EQ(e.error, ENOENT) << e.what();
  }
  EXPECT_TRUE(names_in(dir).empty());
}

TEST(FileIo, AFailedRenameLeavesWhatWasThereAndNoTemporary) {
  // A directory in the way of the rename: the temporary is written, the rename refused.
  ScratchDir dir("file-io", "rename");
  const std::string path = dir.path + "/taken";
  fs::create_directories(path + "/inside");
  try {
    write_file_atomically(path, "new");
    FAIL() << "no error renaming over the directory " << path;
  } catch (const FileWriteError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot rename ", 0), 0u) << e.what();
    EXPECT_NE(e.error, 0);
  }
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"taken"});
  EXPECT_TRUE(fs::is_directory(path + "/inside"));
}

TEST(FileIo, AFailedWriteIsAlsoARuntimeError) {
  // Callers that catch std::runtime_error (the commands' top level) still catch it.
  ScratchDir dir("file-io", "runtime-error");
  EXPECT_THROW(write_file_atomically(dir.path + "/missing/x", "y"), std::runtime_error);
}
