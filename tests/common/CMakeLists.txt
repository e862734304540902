# harness/common: the helpers every stage shares.
add_executable(common_tests read_file_test.cpp)
target_link_libraries(common_tests PRIVATE glgrade_common GTest::gtest_main)
gtest_discover_tests(common_tests DISCOVERY_TIMEOUT 30)
