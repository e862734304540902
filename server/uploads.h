// A submission's files from a multipart request: the one place where upload names, sizes and
// archives are decided for the service (the rules themselves are sandbox/upload.h's). Plain
// files keep their name; archives are unpacked under the same limits, their folders flattened
// (students zip the folder of their project).
#pragma once

#include <httplib.h>

#include <string>
#include <vector>

#include "sandbox/upload.h"
#include "store.h"

namespace glgrade::server {

// How the files' names are taken. A student's files keep the name the student gave them on
// Windows (spaces, diacritics, PATRAT.C: sandbox::check_student_name), as the runner takes
// them and shows them back; an instructor's rubric files are written under their own names
// and named by the rubric, so they keep to safe names ([A-Za-z0-9._-]: check_upload_name).
enum class Names { students, safe };

// The parts named `field` as files; throws ApiError: 413 over a size limit, 422 a bad name (the
// message says what to rename), too many files, a bad archive, or none at all.
std::vector<NamedBytes> uploaded_files(const httplib::Request& req, const std::string& field,
                                       const sandbox::UploadLimits& limits, Names names);

// A digest of the files by name and content, for "same files, same rubric version".
std::string files_digest(const std::vector<NamedBytes>& files);

}  // namespace glgrade::server
