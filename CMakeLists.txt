cmake_minimum_required(VERSION 3.25)
project(glgrade LANGUAGES C CXX)

# Everything is built from Debian packages; .ci/run and scripts/setup.sh install them.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_C_STANDARD 17)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# A developer's ccache, when there is one, makes rebuilds in several checkouts cheap (set
# CCACHE_BASEDIR to the folder above them). CI has none and builds as before.
find_program(GLGRADE_CCACHE ccache)
if(GLGRADE_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER ${GLGRADE_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${GLGRADE_CCACHE})
endif()

# Our binaries link with lld: GNU ld spends ~10x longer on libOSMesa/libLLVM.
add_link_options(-fuse-ld=lld)

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
# One argument parser for every command line (cli/commands.h).
find_package(CLI11 2 REQUIRED)

enable_testing()

# Where the runtime's headers and the built runner live; the build stage and tests use these.
set(GLGRADE_INCLUDE_DIR ${CMAKE_SOURCE_DIR}/harness/include)

# Developers may leave out folders that are mid-change: -DGLGRADE_SKIP="tests/compare;bench".
set(GLGRADE_SKIP "" CACHE STRING "Folders (relative to the source root) not to build")

foreach(dir harness/common sandbox harness/script harness/runtime harness/vrml harness/compare harness/build harness/run
            harness/grade server tests bench)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT dir IN_LIST GLGRADE_SKIP)
    add_subdirectory(${dir})
  endif()
endforeach()

if(EXISTS ${CMAKE_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
