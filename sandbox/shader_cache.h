// Spec::shader_cache as the box sees it: its mount and its environment.
//
//   off    MESA_SHADER_CACHE_DISABLE=true
//   read   /glgrade/shader-cache  Spec::shader_cache.host_dir, read-only; Mesa's own cache on the
//          box's tmpfs (/tmp/mesa-shaders), with every database found in the folder listed in
//          MESA_DISK_CACHE_READ_ONLY_FOZ_DBS (Mesa opens those read-only, beside its own)
//   write  /glgrade/shader-cache  the folder, writable, as Mesa's cache itself; the box runs as
//          kShaderWriterUid (chain.h), which alone owns what Mesa writes there
//
// A read-mode box whose folder holds no database yet runs as with off. Whatever a database holds,
// the runs that read it execute: one that a UID other than the writer's and the host's owns, or
// that its group or other users may write (as the folders of glgrade before 2026-12-23 were), is
// not listed.
#pragma once

#include <string>
#include <vector>

#include "sandbox/sandbox.h"

namespace glgrade::sandbox {

inline constexpr const char* kBoxShaderCache = "/glgrade/shader-cache";
inline constexpr const char* kBoxShaderScratch = "/tmp/mesa-shaders";

// The databases a read-mode box would list: Mesa's name for each, relative to the folder
// ("mesa_shader_cache_sf/<build id>/llvmpipe/foz_cache"), at most the 7 Mesa takes; only those
// nobody but the writer and the host could have written (above).
std::vector<std::string> shader_databases(const std::string& host_dir);

// Appends the bind (read or write); returns what is wrong (empty when fine).
std::string append_shader_cache_args(const ShaderCache& c, std::vector<std::string>* bwrap_args);

// The box's MESA_* entries for it.
std::vector<std::string> shader_cache_environment(const ShaderCache& c);

}  // namespace glgrade::sandbox
