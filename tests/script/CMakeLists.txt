# The event script's parser alone (harness/script): bounds, messages, cost. No runtime needed.
add_executable(script_tests script_bounds_test.cpp)
target_link_libraries(script_tests PRIVATE glgrade_script GTest::gtest_main)
gtest_discover_tests(script_tests DISCOVERY_TIMEOUT 30)
