add_executable(glgrade main.cpp run_command.cpp compare_command.cpp pool_daemon.cpp)
target_include_directories(glgrade PRIVATE ${CMAKE_SOURCE_DIR}/harness ${CMAKE_SOURCE_DIR})
target_link_libraries(glgrade PRIVATE glgrade_run glgrade_common CLI11::CLI11 Threads::Threads)
# `glgrade compare` runs glgrade-compare: its OpenCV and OpenImageIO would cost every `glgrade run`
# most of a second of start-up if they were linked here.
target_compile_definitions(glgrade PRIVATE GLGRADE_COMPARE_BIN="$<TARGET_FILE:glgrade-compare>")
add_dependencies(glgrade glgrade-compare glgrade_toolchain)
if(TARGET glgrade-vrml)
  add_dependencies(glgrade glgrade-vrml)
endif()
set_target_properties(glgrade PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
