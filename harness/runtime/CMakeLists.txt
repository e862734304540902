# The GLAUX runtime: a shared library the student's code links against (every GL/GLU/aux call
# of the student's objects is redirected to a counting __wrap_ function exported here), and the
# runner executable that loads the student's shared object.
set(GLGRADE_RUNTIME_PARTS)
foreach(part trace shapes image font)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

add_library(glgrade_runtime SHARED
  core/aux_api.cpp
  core/channel.cpp
  core/clock.cpp
  core/events.cpp
  core/player.cpp
  core/window.cpp
  core/winapi.cpp)
target_include_directories(glgrade_runtime
  PUBLIC ${GLGRADE_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/harness)
target_link_libraries(glgrade_runtime
  PUBLIC PkgConfig::OSMESA PkgConfig::GLU nlohmann_json::nlohmann_json glgrade_script)
foreach(lib glgrade_rt_trace glgrade_rt_trace_aux glgrade_rt_shapes glgrade_rt_image glgrade_rt_font)
  if(TARGET ${lib})
    get_target_property(type ${lib} TYPE)
    if(type STREQUAL "OBJECT_LIBRARY")
      target_link_libraries(glgrade_runtime PRIVATE ${lib})
    else()
      # Nothing in the library references these: only the student's .so does, at load time.
      target_link_libraries(glgrade_runtime PRIVATE $<LINK_LIBRARY:WHOLE_ARCHIVE,${lib}>)
    endif()
  endif()
endforeach()
set_target_properties(glgrade_runtime PROPERTIES
  OUTPUT_NAME glgrade_runtime
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/runtime)

# libtcc (Debian libtcc-dev, a static library) compiles C submissions inside the runner; its
# libtcc1.a and headers come from the tcc package, found at run time under /usr.
find_library(GLGRADE_LIBTCC NAMES libtcc.a tcc REQUIRED)
find_path(GLGRADE_LIBTCC_INCLUDE libtcc.h REQUIRED)
add_executable(glgrade-runner runner/main.cpp runner/load_so.cpp runner/load_tcc.cpp)
target_include_directories(glgrade-runner PRIVATE ${GLGRADE_LIBTCC_INCLUDE})
target_link_libraries(glgrade-runner PRIVATE glgrade_runtime glgrade_common ${GLGRADE_LIBTCC} ${CMAKE_DL_LIBS})
set_target_properties(glgrade-runner PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/runtime
  BUILD_RPATH "$ORIGIN")
