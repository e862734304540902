# The `glgrade` command as a user runs it: options, --help, exit statuses and their messages.
add_executable(cli_tests cli_test.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
# glgrade is defined in cli/, added after tests/; the name resolves at generate time.
target_compile_definitions(cli_tests PRIVATE
  GLGRADE_BIN="$<TARGET_FILE:glgrade>"
  REFERENCE_LABS_DIR="${CMAKE_SOURCE_DIR}/reference_labs")
add_dependencies(cli_tests glgrade)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
