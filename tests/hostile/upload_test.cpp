// Hostile uploads: names and archives that try to write outside the submission directory.
#include "sandbox/upload.h"

#include <archive.h>
#include <archive_entry.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <map>

namespace glgrade::hostile {
namespace {

using sandbox::UploadedFile;

struct Entry {
  std::string name;
  std::string data;
  mode_t type = AE_IFREG;
  std::string link;  // symlink target or hardlink source
};

// Builds an archive in memory with libarchive ("zip" or "tar").
std::string make_archive(const std::string& format, const std::vector<Entry>& entries) {
  archive* a = archive_write_new();
  if (format == "zip")
    archive_write_set_format_zip(a);
  else
    archive_write_set_format_pax_restricted(a);
  std::vector<char> buf(1 << 20);
  size_t used = 0;
  archive_write_open_memory(a, buf.data(), buf.size(), &used);
  for (const Entry& e : entries) {
    archive_entry* en = archive_entry_new();
    archive_entry_set_pathname(en, e.name.c_str());
    archive_entry_set_filetype(en, e.type);
    archive_entry_set_perm(en, 0644);
    if (e.type == AE_IFLNK) archive_entry_set_symlink(en, e.link.c_str());
    if (e.type == AE_IFREG && !e.link.empty()) archive_entry_set_hardlink(en, e.link.c_str());
    archive_entry_set_size(en, e.type == AE_IFREG ? static_cast<la_int64_t>(e.data.size()) : 0);
    archive_write_header(a, en);
    if (!e.data.empty()) archive_write_data(a, e.data.data(), e.data.size());
    archive_entry_free(en);
  }
  archive_write_close(a);
  archive_write_free(a);
  return std::string(buf.data(), used);
}

class Dest {
 public:
  Dest() {
    char t[] = "/tmp/glgrade-upload-XXXXXX";
    root_ = ::mkdtemp(t);
    ::mkdir((root_ + "/sub").c_str(), 0755);
    fd_ = ::open((root_ + "/sub").c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  }
  ~Dest() {
    ::close(fd_);
    std::filesystem::remove_all(root_);
  }
  int fd() const { return fd_; }
  // Everything under the root other than the destination itself.
  size_t entries_outside() const {
    size_t n = 0;
    for (auto& e : std::filesystem::recursive_directory_iterator(root_)) {
      if (e.path().string().rfind(root_ + "/sub", 0) != 0) ++n;
    }
    return n;
  }

 private:
  std::string root_;
  int fd_;
};

class ZipSlip : public testing::TestWithParam<std::tuple<const char*, const char*>> {};

TEST_P(ZipSlip, ArchiveEntryIsRefusedAndNothingWritten) {
  auto [format, name] = GetParam();
  std::string archive = make_archive(format, {{"main.cpp", "int main(){}"}, {name, "pwned"}});
  std::vector<UploadedFile> files;
  std::string err = sandbox::extract_archive(archive, {}, &files);
  EXPECT_FALSE(err.empty()) << name;
  Dest d;
  if (err.empty()) sandbox::write_uploads(d.fd(), files);
  EXPECT_EQ(d.entries_outside(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Hostile, ZipSlip,
                         testing::Combine(testing::Values("zip", "tar"),
                                          testing::Values("../evil.cpp", "sub/../../evil.cpp",
                                                          "/tmp/evil.cpp", "..", "./x/../../e",
                                                          "a\\..\\..\\evil", ".bashrc")));

// Names that are only odd (an option for gcc, a space, a student's diacritics) are the
// student's own: kept as their names, but written under safe ones, inside the destination.
TEST(Hostile, ArchiveEntryNamedLikeAnOptionIsStagedUnderASafeName) {
  for (const char* format : {"zip", "tar"}) {
    std::string archive = make_archive(format, {{"main.cpp", "int main(){}"},
                                                {"-fplugin=evil.so", "x"},
                                                {"x y.cpp", "y"},
                                                {"temă/lab 2 pătrat.c", "z"}});
    std::vector<UploadedFile> files;
    ASSERT_EQ(sandbox::extract_archive(archive, {}, &files), "") << format;
    ASSERT_EQ(files.size(), 4u);
    std::map<std::string, std::string> staged;
    for (const UploadedFile& f : files) {
      EXPECT_EQ(sandbox::check_upload_name(f.name), "") << f.name;
      staged[f.student_name.empty() ? f.name : f.student_name] = f.name;
    }
    EXPECT_EQ(staged["main.cpp"], "main.cpp");
    EXPECT_EQ(staged["-fplugin=evil.so"], "_fplugin_evil.so");
    EXPECT_EQ(staged["x y.cpp"], "x_y.cpp");
    EXPECT_EQ(staged["temă/lab 2 pătrat.c"], "tema/lab_2_patrat.c");
    Dest d;
    ASSERT_EQ(sandbox::write_uploads(d.fd(), files), "");
    EXPECT_EQ(d.entries_outside(), 0u);
    struct stat st;
    EXPECT_EQ(::fstatat(d.fd(), "_fplugin_evil.so", &st, AT_SYMLINK_NOFOLLOW), 0);
  }
}

TEST(Hostile, ArchiveSymlinkEntryIsRefused) {
  for (const char* format : {"zip", "tar"}) {
    // The classic two-step: a link to outside, then a file written through it.
    std::string archive =
        make_archive(format, {{"out", "", AE_IFLNK, ".."}, {"out/evil.cpp", "pwned"}});
    std::vector<UploadedFile> files;
    EXPECT_FALSE(sandbox::extract_archive(archive, {}, &files).empty()) << format;
  }
}

TEST(Hostile, ArchiveHardlinkAndDeviceEntriesAreRefused) {
  std::string hard = make_archive("tar", {{"a.cpp", "x"}, {"b.cpp", "", AE_IFREG, "/etc/shadow"}});
  std::string dev = make_archive("tar", {{"tty", "", AE_IFCHR}});
  std::string fifo = make_archive("tar", {{"pipe", "", AE_IFIFO}});
  std::vector<UploadedFile> files;
  EXPECT_FALSE(sandbox::extract_archive(hard, {}, &files).empty());
  EXPECT_FALSE(sandbox::extract_archive(dev, {}, &files).empty());
  EXPECT_FALSE(sandbox::extract_archive(fifo, {}, &files).empty());
}

TEST(Hostile, ArchiveBombIsBounded) {
  // 8 MiB of zeros compresses to a few KiB in a zip.
  std::string zeros(8 << 20, '\0');
  std::string archive = make_archive("zip", {{"big.cpp", zeros}});
  sandbox::UploadLimits limits;
  std::vector<UploadedFile> files;
  std::string err = sandbox::extract_archive(archive, limits, &files);
  EXPECT_NE(err.find("larger than"), std::string::npos) << err;
}

TEST(Hostile, PlainUploadNamesWithDotDotAreRefused) {
  for (const char* name : {"../main.cpp", "/etc/passwd", "a/../../b", "..", "con\nsole.cpp"}) {
    EXPECT_FALSE(sandbox::check_uploads({{name, "x"}}).empty()) << name;
  }
  Dest d;
  // write_uploads re-checks, so a caller that skipped the check still cannot escape.
  EXPECT_FALSE(sandbox::write_uploads(d.fd(), {{"../escaped.cpp", "x"}}).empty());
  EXPECT_EQ(d.entries_outside(), 0u);
}

// The service's worker writes a student's files under their own names (the runner stages them
// under safe ones): such a name is written, and one that could leave the folder, a name the
// runner refuses, or a planted link is not followed.
TEST(Hostile, StudentNamedFilesAreWrittenOnlyInsideAndNeverThroughALink) {
  Dest d;
  ASSERT_EQ(sandbox::write_student_files(d.fd(), {{"lab 2 p\xc4\x83trat.c", "x"}, {"-o.h", "y"}}),
            "");
  struct stat st;
  EXPECT_EQ(::fstatat(d.fd(), "lab 2 p\xc4\x83trat.c", &st, AT_SYMLINK_NOFOLLOW), 0);
  EXPECT_TRUE(S_ISREG(st.st_mode));
  for (const char* name : {"../escaped.c", "a/b.c", "..", ".hidden.c", "con\nsole.c", "C:\\x.c"})
    EXPECT_FALSE(sandbox::write_student_files(d.fd(), {{name, "x"}}).empty()) << name;
  EXPECT_FALSE(sandbox::write_student_files(d.fd(), {{"a.c", "1"}, {"a.c", "2"}}).empty());
  ASSERT_EQ(::symlinkat("/tmp/glgrade-planted-target", d.fd(), "planted.c"), 0);
  EXPECT_FALSE(sandbox::write_student_files(d.fd(), {{"planted.c", "x"}}).empty());
  EXPECT_NE(::access("/tmp/glgrade-planted-target", F_OK), 0) << "written through a link";
  EXPECT_EQ(d.entries_outside(), 0u);
}

// The other side: an ordinary submission archive, with a folder, is unpacked.
TEST(Hostile, OrdinaryArchiveIsUnpacked) {
  for (const char* format : {"zip", "tar"}) {
    std::string archive = make_archive(
        format,
        {{"lab3/", "", AE_IFDIR}, {"lab3/main.cpp", "int main(){}"}, {"lab3/util.h", "//"}});
    std::vector<UploadedFile> files;
    ASSERT_EQ(sandbox::extract_archive(archive, {}, &files), "") << format;
    ASSERT_EQ(files.size(), 2u);
    EXPECT_EQ(files[0].name, "lab3/main.cpp");
    Dest d;
    ASSERT_EQ(sandbox::write_uploads(d.fd(), files), "");
    struct stat st;
    EXPECT_EQ(::fstatat(d.fd(), "lab3/util.h", &st, AT_SYMLINK_NOFOLLOW), 0);
  }
}

}  // namespace
}  // namespace glgrade::hostile
