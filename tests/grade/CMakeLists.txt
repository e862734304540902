# Tests of harness/grade: trace conditions read against run.json values built in the test.
if(NOT TARGET glgrade_grade)
  message(STATUS "tests/grade skipped: harness/grade is not built")
  return()
endif()
add_executable(grade_conditions_test conditions_test.cpp)
target_link_libraries(grade_conditions_test PRIVATE glgrade_grade GTest::gtest_main)
gtest_discover_tests(grade_conditions_test)
