# glgrade-vrml, driven as the host drives it: a child process whose fd 3 is a pipe.
if(NOT TARGET glgrade-vrml)
  message(FATAL_ERROR "tests/vrml needs glgrade-vrml (harness/vrml), which is not configured; to "
                      "leave these tests out on purpose, add tests/vrml to GLGRADE_SKIP too")
endif()
add_executable(vrml_tests
  vrml_render_test.cpp
  vrml_trace_test.cpp
  vrml_protocol_test.cpp
  vrml_child.cpp
)
target_link_libraries(vrml_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(vrml_tests PRIVATE GLGRADE_VRML_EXE="$<TARGET_FILE:glgrade-vrml>")
target_compile_options(vrml_tests PRIVATE -Wall -Wextra)
add_dependencies(vrml_tests glgrade-vrml)
gtest_discover_tests(vrml_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)
