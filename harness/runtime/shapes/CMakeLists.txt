# GLAUX shapes (display-list cached, as the original builds them) and the colour-map functions.
# An OBJECT library so every aux entry point lands in the runtime's shared object even when
# nothing inside the runtime references it.
set(teapot_json ${CMAKE_CURRENT_SOURCE_DIR}/data/teapot-patches.json)
set(teapot_header ${CMAKE_CURRENT_BINARY_DIR}/generated/teapot_data.h)
add_custom_command(
  OUTPUT ${teapot_header}
  COMMAND ${CMAKE_COMMAND} -DIN=${teapot_json} -DOUT=${teapot_header}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/gen_teapot.cmake
  DEPENDS ${teapot_json} ${CMAKE_CURRENT_SOURCE_DIR}/gen_teapot.cmake
  COMMENT "Baking the Newell teapot patches into teapot_data.h"
  VERBATIM)

add_library(glgrade_rt_shapes OBJECT
  shape_cache.cpp
  quadric_shapes.cpp
  box_torus.cpp
  platonic.cpp
  teapot.cpp
  colormap.c
  ${teapot_header})
target_include_directories(glgrade_rt_shapes
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../../include ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(glgrade_rt_shapes PUBLIC PkgConfig::GLU PkgConfig::OSMESA m)
target_compile_options(glgrade_rt_shapes PRIVATE -Wall -Wextra)
