# Image comparison: pure metrics over two RGBA frames, evidence images, and `glgrade compare`.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
# Debian's OpenImageIO CMake config insists on the openimageio-tools binaries; pkg-config
# describes the library alone.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_library(glgrade_compare STATIC
  image_io.cpp
  settings.cpp
  deviation.cpp
  ssim.cpp
  flip.cpp
  colour.cpp
  shape.cpp
  compare.cpp
  evidence.cpp
  report.cpp
  cli.cpp
)
target_include_directories(glgrade_compare PUBLIC ${CMAKE_SOURCE_DIR})
# Evidence and loading go through OpenImageIO; OpenCV is limited to core+imgproc here.
target_link_libraries(glgrade_compare
  PUBLIC opencv_core opencv_imgproc nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::OIIO)
target_include_directories(glgrade_compare SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(glgrade_compare PRIVATE -Wall -Wextra)

# Standalone entry point for local testing; the `glgrade` binary calls cli_main() itself.
add_executable(glgrade-compare main.cpp)
target_link_libraries(glgrade-compare PRIVATE glgrade_compare)
