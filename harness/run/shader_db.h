// Where a grader keeps llvmpipe's compiled shaders between runs (sandbox::ShaderCache): a folder
// beside its reference renders, one per kind of machine, since what Mesa stores there is machine
// code for this CPU (a cache folder shared by machines of different kinds must not mix them).
#pragma once

#include <string>

namespace glgrade::run {

// Makes `cache_root`/shaders/<this machine's kind>-<writer UID>/ (readable by every box,
// writable by sandbox::kShaderWriterUid's alone) and returns it; "" with `why` when a box could
// not use it: a folder on the way that other users may not search (the slots' UIDs could not
// reach it), a file system without ACLs under a host that is not root, or no folder at all.
std::string shader_db_folder(const std::string& cache_root, std::string* why = nullptr);

}  // namespace glgrade::run
