add_executable(glgrade_sandbox_tests
  launcher_test.cpp
  privilege_test.cpp
  upload_names_test.cpp
  shader_cache_test.cpp
  verdict_test.cpp
)
target_link_libraries(glgrade_sandbox_tests PRIVATE glgrade_sandbox GTest::gtest_main)
gtest_discover_tests(glgrade_sandbox_tests PROPERTIES TIMEOUT 60)
