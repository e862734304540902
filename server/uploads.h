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

// The parts named `field` as files; throws ApiError: 413 over a size limit, 422 a bad name, too
// many files, a bad archive, or none at all.
std::vector<NamedBytes> uploaded_files(const httplib::Request& req, const std::string& field,
                                       const sandbox::UploadLimits& limits);

// A digest of the files by name and content, for "same files, same rubric version".
std::string files_digest(const std::vector<NamedBytes>& files);

}  // namespace glgrade::server
