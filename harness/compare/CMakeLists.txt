# Image comparison: pure metrics over two RGBA frames, evidence images, and `glgrade compare`.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
pkg_check_modules(COMPARE_PNG REQUIRED IMPORTED_TARGET libpng)

# The pure comparison (OpenCV core+imgproc only): nothing is read or written.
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
  filter.cpp
)
# The repository root, so includes read "harness/compare/...".
target_include_directories(glgrade_compare_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_include_directories(glgrade_compare_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(glgrade_compare_core PUBLIC opencv_core opencv_imgproc nlohmann_json::nlohmann_json)
target_compile_options(glgrade_compare_core PRIVATE -Wall -Wextra)

# Everything: core + PNG reading and evidence writing (libpng) + the CLI entry point. What the
# grader links; its run-time libraries are listed in image_io.h. Not OpenImageIO nor OpenCV's
# imgcodecs: Debian's pull in GDAL, FFmpeg and 140-260 shared libraries, 0.2-1 s at every
# process start.
add_library(glgrade_compare STATIC image_io.cpp evidence_io.cpp cli.cpp)
target_link_libraries(glgrade_compare PUBLIC glgrade_compare_core PRIVATE PkgConfig::COMPARE_PNG glgrade_common CLI11::CLI11)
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
# AVX-512 again, 512-bit vectors preferred, with contraction off: AVX-512 has FMA, and a
# fused multiply-add would round differently from the other two builds.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_sources(glgrade_compare_core PRIVATE flip_avx2.cpp flip_avx512.cpp)
  set_source_files_properties(flip_avx2.cpp PROPERTIES COMPILE_OPTIONS
                              "-O3;-fno-math-errno;-fno-trapping-math;-mavx2;-fno-thread-jumps")
  set_source_files_properties(flip_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "-O3;-fno-math-errno;-fno-trapping-math;-mavx512f;-mprefer-vector-width=512;-ffp-contract=off;-fno-thread-jumps")
  set_source_files_properties(flip.cpp PROPERTIES COMPILE_DEFINITIONS GLGRADE_FLIP_AVX2)
  # The filter passes' FMA chain for AVX-512 (filter.h): OpenCV's own loops stop at AVX2.
  target_sources(glgrade_compare_core PRIVATE filter_avx512.cpp)
  set_source_files_properties(filter_avx512.cpp PROPERTIES COMPILE_OPTIONS "-O3;-mavx512f")
  set_source_files_properties(filter.cpp PROPERTIES COMPILE_DEFINITIONS GLGRADE_FILTER_AVX512)
endif()
