# Tests of harness/runtime/trace: counters, glBegin modes, state snapshot, the generated wrap
# list, and the student-.so linking scheme end to end.
if(NOT TARGET glgrade_rt_trace)
  # A missing part must fail the configure, not shrink the suite without a word.
  message(FATAL_ERROR "tests/trace needs harness/runtime/trace (glgrade_rt_trace), which is not "
                      "configured; to leave these tests out on purpose, add tests/trace to "
                      "GLGRADE_SKIP too")
endif()

# The system interpreter: the build must not depend on a developer's Python setup.
find_program(GLGRADE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
get_filename_component(_repo ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(_trace_test_defs
    GLGRADE_TEST_WRAP_RSP="${GLGRADE_WRAP_RSP}"
    GLGRADE_TEST_CC="${CMAKE_C_COMPILER}"
    GLGRADE_TEST_INCLUDE_DIR="${_repo}/harness/include"
    GLGRADE_TEST_PYTHON="${GLGRADE_PYTHON3}"
    GLGRADE_TEST_GENERATOR="${_repo}/harness/runtime/trace/gen_wrappers.py"
    GLGRADE_TEST_GL_H="/usr/include/GL/gl.h"
    GLGRADE_TEST_GLU_H="/usr/include/GL/glu.h"
    GLGRADE_TEST_AUX_H="${_repo}/harness/include/GL/glaux.h")

# GL and GLU only: links without the aux runtime, as the team rules for this part require.
add_executable(trace_test trace_counts_test.cpp trace_snapshot_test.cpp trace_link_test.cpp
                          trace_wraplist_test.cpp trace_generator_test.cpp flush_hook.cpp
                          student_so.cpp)
target_link_libraries(trace_test PRIVATE glgrade_rt_trace GTest::gtest_main)
target_compile_definitions(trace_test PRIVATE ${_trace_test_defs})
# The dlopen'ed student objects resolve __wrap_* against this executable, as against the runner.
set_target_properties(trace_test PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(trace_test)

add_executable(trace_aux_test trace_aux_test.cpp fake_aux_runtime.cpp flush_hook.cpp
                              student_so.cpp)
target_link_libraries(trace_aux_test PRIVATE glgrade_rt_trace glgrade_rt_trace_aux
                                             GTest::gtest_main)
target_compile_definitions(trace_aux_test PRIVATE ${_trace_test_defs})
set_target_properties(trace_aux_test PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(trace_aux_test)
