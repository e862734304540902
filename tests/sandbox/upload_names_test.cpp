#include <gtest/gtest.h>

#include "sandbox/upload.h"

namespace glgrade::sandbox {
namespace {

TEST(UploadNames, AcceptsOrdinaryNames) {
  for (const char* n : {"main.cpp", "Lab_3-final.CPP", "lab3/main.cpp", "a/b/c.h", "x"}) {
    EXPECT_EQ(check_upload_name(n), "") << n;
  }
}

TEST(UploadNames, RefusesTraversalHiddenOptionsAndOddCharacters) {
  for (const char* n : {"", "..", ".", "../a", "a/..", "/abs", "a//b", "a/", ".hidden", "-o",
                        "a b", "a\\b", "ä.cpp", "a:b", "a$b"}) {
    EXPECT_NE(check_upload_name(n), "") << n;
  }
}

TEST(UploadNames, DepthAndLengthBounds) {
  UploadLimits l;
  l.max_depth = 2;
  EXPECT_EQ(check_upload_name("a/b", l), "");
  EXPECT_NE(check_upload_name("a/b/c", l), "");
  l.max_name_bytes = 5;
  EXPECT_EQ(check_upload_name("abcde", l), "");
  EXPECT_NE(check_upload_name("abcdef", l), "");
}

TEST(UploadNames, CountSizeAndDuplicateBounds) {
  UploadLimits l;
  l.max_files = 2;
  l.max_file_bytes = 4;
  l.max_total_bytes = 6;
  EXPECT_EQ(check_uploads({{"a", "1234"}, {"b", "12"}}, l), "");
  EXPECT_NE(check_uploads({{"a", "12345"}}, l), "");
  EXPECT_NE(check_uploads({{"a", "1234"}, {"b", "123"}}, l), "");
  EXPECT_NE(check_uploads({{"a", "1"}, {"b", "1"}, {"c", "1"}}, l), "");
  EXPECT_NE(check_uploads({{"a", "1"}, {"a", "1"}}, l), "");
  EXPECT_NE(check_uploads({{"a", "1"}, {"a/b", "1"}}, l), "");
}

TEST(UploadNames, ArchiveSniffing) {
  EXPECT_TRUE(looks_like_archive(std::string("PK\x03\x04rest", 8)));
  EXPECT_TRUE(looks_like_archive("\x1f\x8b\x08"));
  EXPECT_FALSE(looks_like_archive("int main() {}"));
}

}  // namespace
}  // namespace glgrade::sandbox
