# The sandbox: launch chain, limits, seccomp, verdicts, safe result reading, uploads.
pkg_check_modules(SECCOMP REQUIRED IMPORTED_TARGET libseccomp)
pkg_check_modules(ACL REQUIRED IMPORTED_TARGET libacl)
find_package(LibArchive REQUIRED)

add_library(glgrade_sandbox STATIC
  access.cpp
  cgroups.cpp
  chain.cpp
  launcher.cpp
  mounts.cpp
  namespaces.cpp
  privilege.cpp
  rlimits.cpp
  safe_read.cpp
  seccomp.cpp
  served.cpp
  shader_cache.cpp
  upload.cpp
  verdict.cpp
)
# The repository root, so that includes read "sandbox/..." and "harness/protocol/...".
target_include_directories(glgrade_sandbox PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(glgrade_sandbox PUBLIC glgrade_common PkgConfig::SECCOMP PkgConfig::ACL LibArchive::LibArchive
                      Threads::Threads)
