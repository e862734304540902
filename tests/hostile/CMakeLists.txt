# One test per attack (docs/sandbox.md lists them with their verdicts). They launch real boxes as
# the slot UIDs 61000+slot, so they need root, bubblewrap and user namespaces, like production.
add_library(glgrade_hostile_box STATIC box.cpp)
target_link_libraries(glgrade_hostile_box PUBLIC glgrade_sandbox GTest::gtest)

add_executable(glgrade_hostile_tests
  compile_attacks_test.cpp
  escape_test.cpp
  host_reading_test.cpp
  resources_test.cpp
  syscall_test.cpp
  upload_test.cpp
)
target_link_libraries(glgrade_hostile_tests PRIVATE glgrade_hostile_box GTest::gtest_main)
gtest_discover_tests(glgrade_hostile_tests PROPERTIES TIMEOUT 60)
