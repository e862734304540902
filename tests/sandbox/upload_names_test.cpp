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
  for (const char* n : {"", "..", ".", "../a", "a/..", "/abs", "a//b", "a/", ".hidden", "-o", "a b",
                        "a\\b", "ä.cpp", "a:b", "a$b"}) {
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

// Staged names stay strict (above); a student's own name is taken as written on Windows.
std::vector<std::string> staged(const std::vector<std::string>& student) {
  std::vector<StagedName> out;
  const std::string why = assign_staged_names(student, {}, &out);
  EXPECT_EQ(why, "");
  std::vector<std::string> names;
  for (const auto& n : out) {
    EXPECT_EQ(check_upload_name(n.staged), "") << n.staged;
    names.push_back(n.staged);
  }
  return names;
}

TEST(StudentNames, WindowsNamesAreAcceptedAndStagedUnderSafeOnes) {
  EXPECT_EQ(staged({"lab 2 pătrat.c"}), std::vector<std::string>{"lab_2_patrat.c"});
  // ș ț with the comma below (U+0219, U+021B) and with the cedilla (U+015F, U+0163).
  EXPECT_EQ(staged({"Școală ț.c"}), std::vector<std::string>{"Scoala_t.c"});
  EXPECT_EQ(staged({"Şcoală ţ.c"}), std::vector<std::string>{"Scoala_t.c"});
  EXPECT_EQ(staged({"ÎNCERCARE â.cpp"}), std::vector<std::string>{"INCERCARE_a.cpp"});
  EXPECT_EQ(staged({"PATRAT.C", "Tema1.CPP", "-o.c"}),
            (std::vector<std::string>{"PATRAT.C", "Tema1.CPP", "_o.c"}));
  EXPECT_EQ(staged({"temă/desen (1).c"}), std::vector<std::string>{"tema/desen__1_.c"});
}

TEST(StudentNames, ASafeNameKeepsItselfAndACollisionIsNumbered) {
  EXPECT_EQ(staged({"a b.c", "a_b.c"}), (std::vector<std::string>{"a_b_2.c", "a_b.c"}));
  EXPECT_EQ(staged({"ă.c", "â.c"}), (std::vector<std::string>{"a.c", "a_2.c"}));
}

TEST(StudentNames, LongNamesAreShortenedBeforeTheExtension) {
  const std::string name = std::string(200, 'x') + " y.cpp";
  const std::vector<std::string> s = staged({name});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_LE(s[0].size(), UploadLimits{}.max_name_bytes);
  EXPECT_EQ(s[0].substr(s[0].size() - 4), ".cpp");
}

TEST(StudentNames, DangerousNamesAreRefusedSayingWhatToRename) {
  for (const std::string& n :
       {std::string(".."), std::string("."), std::string(".ascuns.c"), std::string("a\\b.c"),
        std::string("a\0b.c", 5), std::string("\x01.c"), std::string("a\x7f.c"),
        std::string("\xc2\x85.c"), std::string("\xff.c"), std::string("\xc0\xaf.c"),
        std::string(256, 'n'), std::string("/etc/passwd"), std::string("a/../b.c"),
        std::string("a//b.c")}) {
    std::vector<StagedName> out;
    const std::string why = assign_staged_names({n}, {}, &out);
    EXPECT_NE(why, "") << n;
    if (n != "a//b.c" && n[0] != '/')
      EXPECT_NE(why.find("rename"), std::string::npos) << n << ": " << why;
    EXPECT_EQ(why.find('\x01'), std::string::npos) << "control characters are not echoed";
  }
  EXPECT_EQ(check_student_name(std::string(255, 'n')), "");
}

TEST(UploadNames, ArchiveSniffing) {
  EXPECT_TRUE(looks_like_archive(std::string("PK\x03\x04rest", 8)));
  EXPECT_TRUE(looks_like_archive("\x1f\x8b\x08"));
  EXPECT_FALSE(looks_like_archive("int main() {}"));
}

}  // namespace
}  // namespace glgrade::sandbox
