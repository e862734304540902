# The per-user pool daemon (server and client sides): `glgrade run` and the grader both use it.
add_library(glgrade_cli_pool STATIC pool_daemon.cpp)
target_include_directories(glgrade_cli_pool PUBLIC ${CMAKE_SOURCE_DIR}/harness ${CMAKE_SOURCE_DIR})
target_link_libraries(glgrade_cli_pool PUBLIC glgrade_run glgrade_common CLI11::CLI11
                                              Threads::Threads)

add_executable(glgrade main.cpp run_command.cpp compare_command.cpp)
target_include_directories(glgrade PRIVATE ${CMAKE_SOURCE_DIR}/harness ${CMAKE_SOURCE_DIR})
target_link_libraries(glgrade PRIVATE glgrade_cli_pool glgrade_run glgrade_common CLI11::CLI11
                                      Threads::Threads)
# `glgrade compare` runs glgrade-compare and `glgrade grade|check|bless|assignments` run
# glgrade-grader: their OpenCV would cost every `glgrade run` start-up time if linked here.
target_compile_definitions(glgrade PRIVATE
  GLGRADE_COMPARE_BIN="$<TARGET_FILE:glgrade-compare>"
  GLGRADE_GRADER_BIN="$<TARGET_FILE:glgrade-grader>")
add_dependencies(glgrade glgrade-compare glgrade-grader glgrade_toolchain)
if(TARGET glgrade-vrml)
  add_dependencies(glgrade glgrade-vrml)
endif()
set_target_properties(glgrade PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(glgrade-grader grade_commands.cpp)
target_link_libraries(glgrade-grader PRIVATE glgrade_grade glgrade_cli_pool CLI11::CLI11
                                             Threads::Threads)
add_dependencies(glgrade-grader glgrade_toolchain)
if(TARGET glgrade-vrml)
  add_dependencies(glgrade-grader glgrade-vrml)
endif()
