// read_file(): the one reader of whole files, on both sides of its cap, and its one error.
#include "common/read_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

namespace glgrade {
namespace {

std::string temp_file(const std::string& name, const std::string& content) {
  const std::string p = ::testing::TempDir() + "/read_file_" + name;
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

std::string error_of(const std::string& path, size_t cap) {
  try {
    read_file(path, cap);
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(ReadFile, FileAtTheCapIsReadWholeAndOneByteMoreIsRefused) {
  const std::string at = temp_file("at", std::string(1024, 'x'));
  EXPECT_EQ(read_file(at, 1024), std::string(1024, 'x'));
  const std::string e = error_of(temp_file("over", std::string(1025, 'x')), 1024);
  EXPECT_NE(e.find("read_file_over: larger than 1 KiB"), std::string::npos) << e;
}

TEST(ReadFile, BinaryContentAndEmptyFilesSurvive) {
  const std::string bytes("a\0b\r\n\xff", 6);
  EXPECT_EQ(read_file(temp_file("bin", bytes), 6), bytes);
  EXPECT_EQ(read_file(temp_file("empty", ""), 0), "");
}

TEST(ReadFile, MissingFileNamesThePathAndTheReason) {
  const std::string e = error_of(::testing::TempDir() + "/no-such-file.json", 10);
  EXPECT_NE(e.find("no-such-file.json: cannot open: No such file or directory"), std::string::npos)
      << e;
}

TEST(ReadFile, FolderAndFifoAreRefusedWithoutHanging) {
  EXPECT_NE(error_of(::testing::TempDir(), 10).find("is a folder"), std::string::npos);
  const std::string fifo = ::testing::TempDir() + "/read_file_fifo";
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(error_of(fifo, 10).find("not a regular file"), std::string::npos);
  ::unlink(fifo.c_str());
}

// /proc reports size 0: the cap still holds while reading.
TEST(ReadFile, FileOfUnknownSizeIsBoundedWhileRead) {
  EXPECT_NE(read_file("/proc/self/status", 1 << 20).find("Name:"), std::string::npos);
  EXPECT_NE(error_of("/proc/self/status", 16).find("larger than 16 bytes"), std::string::npos);
}

TEST(ReadFile, SizesAreWrittenInTheirLargestExactUnit) {
  EXPECT_EQ(size_words(4u << 20), "4 MiB");
  EXPECT_EQ(size_words(64u << 10), "64 KiB");
  EXPECT_EQ(size_words(1000), "1000 bytes");
}

}  // namespace
}  // namespace glgrade
