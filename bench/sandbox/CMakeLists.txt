# Sandbox overhead benchmark (docs/sandbox.md reports its figures). Not run by ctest.
add_executable(glgrade_bench_sandbox overhead.cpp)
target_link_libraries(glgrade_bench_sandbox PRIVATE glgrade_sandbox)
