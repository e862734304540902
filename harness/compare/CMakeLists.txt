# Image comparison: pure metrics over two RGBA frames, evidence images, and `glgrade compare`.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
# Debian's OpenImageIO CMake config insists on the openimageio-tools binaries; pkg-config
# describes the library alone.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# The pure comparison (OpenCV core+imgproc only). Split from the file I/O because Debian's
# OpenImageIO drags ~250 shared libraries in and adds about a second to every process start.
add_library(glgrade_compare_core STATIC
  image.cpp
  settings.cpp
  deviation.cpp
  ssim.cpp
  flip.cpp
  colour.cpp
  shape.cpp
  compare.cpp
  evidence.cpp
  report.cpp
)
# The repository root, so includes read "harness/compare/...".
target_include_directories(glgrade_compare_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_include_directories(glgrade_compare_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(glgrade_compare_core PUBLIC opencv_core opencv_imgproc nlohmann_json::nlohmann_json)
target_compile_options(glgrade_compare_core PRIVATE -Wall -Wextra)

# Everything: core + PNG loading/evidence writing (OpenImageIO) + the CLI entry point.
add_library(glgrade_compare STATIC image_io.cpp evidence_io.cpp cli.cpp)
target_link_libraries(glgrade_compare PUBLIC glgrade_compare_core PRIVATE PkgConfig::OIIO glgrade_common CLI11::CLI11)
target_compile_options(glgrade_compare PRIVATE -Wall -Wextra)

# Standalone entry point for local testing; the `glgrade` binary calls cli_main() itself.
add_executable(glgrade-compare main.cpp)
target_link_libraries(glgrade-compare PRIVATE glgrade_compare)

# The per-pixel loops of the metrics are written branch-free to vectorise; -O3 lets GCC do it.
# No code here reads errno or floating-point exception flags, so sqrt may be a plain
# instruction and both arms of a select may be computed.
set_source_files_properties(flip.cpp ssim.cpp deviation.cpp shape.cpp
                            PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fno-trapping-math")
# FLIP's per-pixel loop again for AVX2, picked at run time by the CPU (flip_pixel.h). Without
# -fno-thread-jumps GCC 12 turns its selects back into branches there and vectorises nothing.
# No FMA: contraction may round the two images' identical computations differently.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_sources(glgrade_compare_core PRIVATE flip_avx2.cpp)
  set_source_files_properties(flip_avx2.cpp PROPERTIES COMPILE_OPTIONS
                              "-O3;-fno-math-errno;-fno-trapping-math;-mavx2;-fno-thread-jumps")
  set_source_files_properties(flip.cpp PROPERTIES COMPILE_DEFINITIONS GLGRADE_FLIP_AVX2)
endif()
