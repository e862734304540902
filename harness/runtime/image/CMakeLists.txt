# auxDIBImageLoad (.bmp) and auxRGBImageLoad (SGI .rgb/.bw), with Windows path spelling.
# OBJECT, so the entry points land in the runtime's shared object unreferenced.
add_library(glgrade_rt_image OBJECT
  load.cpp
  win_path.cpp
  bmp.cpp
  sgi.cpp)
target_include_directories(glgrade_rt_image
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../../include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_SOURCE_DIR}/../font)
# glaux.h pulls in GL headers; glgrade_rt_log comes from the runtime core (or the test).
target_link_libraries(glgrade_rt_image PUBLIC PkgConfig::OSMESA glgrade_common)
target_compile_options(glgrade_rt_image PRIVATE -Wall -Wextra)
