#include "uploads.h"

#include <algorithm>
#include <set>

#include "auth.h"
#include "http.h"

namespace glgrade::server {

namespace {
bool archive_name(const std::string& n) {
  std::string l = n;
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* ext : {".zip", ".tar", ".tgz", ".tar.gz", ".tar.bz2", ".tar.xz"}) {
    const std::string e = ext;
    if (l.size() > e.size() && l.compare(l.size() - e.size(), e.size(), e) == 0) return true;
  }
  return false;
}

// A name (cut at 80 bytes) or a message (at 400) without its control characters.
std::string printable(const std::string& s, size_t max = 80) {
  std::string out;
  for (unsigned char c : s.substr(0, max))
    out += (c < 0x20 || c == 0x7f) ? '?' : static_cast<char>(c);
  return out;
}
}  // namespace

std::vector<NamedBytes> uploaded_files(const httplib::Request& req, const std::string& field,
                                       const sandbox::UploadLimits& limits, Names names) {
  std::vector<sandbox::UploadedFile> files;
  uint64_t total = 0;
  auto add = [&](std::string name, std::string data) {
    if (data.size() > limits.max_file_bytes)
      fail(413, printable(name) + " has " + std::to_string(data.size()) +
                    " bytes; a file has at most " + std::to_string(limits.max_file_bytes));
    total += data.size();
    if (total > limits.max_total_bytes)
      fail(413, "the files have more than " + std::to_string(limits.max_total_bytes) +
                    " bytes together");
    if (files.size() >= limits.max_files)
      fail(422, "more than " + std::to_string(limits.max_files) + " files");
    files.push_back({std::move(name), std::move(data)});
  };
  const auto range = req.files.equal_range(field);
  for (auto it = range.first; it != range.second; ++it) {
    const httplib::MultipartFormData& part = it->second;
    const std::string& name = part.filename;
    if (name.empty()) fail(422, "a file part has no file name");
    if (name.find('/') != std::string::npos)
      fail(422, printable(name) +
                    ": a file name with '/' in it (a folder separator); rename the file, or send "
                    "the folder as a zip");
    const std::string why = names == Names::students ? sandbox::check_student_name(name, limits)
                                                     : sandbox::check_upload_name(name, limits);
    if (!why.empty()) fail(422, "file name refused: " + printable(why, 400));
    if (archive_name(name) || sandbox::looks_like_archive(part.content)) {
      if (!archive_name(name)) fail(422, printable(name) + ": an archive under another name");
      std::vector<sandbox::UploadedFile> inside;
      if (std::string why = sandbox::extract_archive(part.content, limits, &inside); !why.empty())
        fail(422, printable(name) + ": " + printable(why, 400));
      for (sandbox::UploadedFile& f : inside) {
        // Flattened, by the student's name of the file or the staged one.
        const std::string& path =
            names == Names::students && !f.student_name.empty() ? f.student_name : f.name;
        const size_t slash = path.rfind('/');
        add(slash == std::string::npos ? path : path.substr(slash + 1), std::move(f.data));
      }
      continue;
    }
    add(name, part.content);
  }
  if (files.empty()) fail(422, "no files: send the program's files as \"" + field + "\" parts");
  if (names == Names::students) {
    // Checked as the runner will stage them: under safe names, one for each.
    std::vector<std::string> student;
    std::set<std::string> seen;
    for (const sandbox::UploadedFile& f : files) {
      if (!seen.insert(f.name).second) fail(422, "duplicate name: " + printable(f.name));
      student.push_back(f.name);
    }
    std::vector<sandbox::StagedName> staged;
    if (std::string why = sandbox::assign_staged_names(student, limits, &staged); !why.empty())
      fail(422, printable(why, 400));
  } else if (std::string why = sandbox::check_uploads(files, limits); !why.empty()) {
    fail(422, printable(why, 400));
  }
  std::vector<NamedBytes> out;
  for (sandbox::UploadedFile& f : files) out.push_back({std::move(f.name), std::move(f.data)});
  return out;
}

std::string files_digest(const std::vector<NamedBytes>& files) {
  std::vector<std::string> parts;
  for (const NamedBytes& f : files) parts.push_back(f.name + "\n" + auth::sha256_hex(f.bytes));
  std::sort(parts.begin(), parts.end());
  std::string all;
  for (const std::string& p : parts) all += p + "\n";
  return auth::sha256_hex(all);
}

}  // namespace glgrade::server
