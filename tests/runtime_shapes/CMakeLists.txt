# Tests of the aux shapes, image loaders and text (harness/runtime/{shapes,image,font}) against
# a real OSMesa context.
if(NOT TARGET glgrade_rt_shapes OR NOT TARGET glgrade_rt_image OR NOT TARGET glgrade_rt_font)
  # A missing part must fail the configure, not shrink the suite without a word.
  message(FATAL_ERROR "tests/runtime_shapes needs harness/runtime's shapes, image and font "
                      "libraries, which are not configured; to leave these tests out on purpose, "
                      "add tests/runtime_shapes to GLGRADE_SKIP too")
endif()
include(GoogleTest)

add_library(runtime_shapes_testlib STATIC test_log.cpp gl_fixture.cpp image_files.cpp)
target_include_directories(runtime_shapes_testlib
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../../harness/runtime)
target_link_libraries(runtime_shapes_testlib
  PUBLIC glgrade_rt_shapes glgrade_rt_font GTest::gtest_main PkgConfig::OSMESA)

function(runtime_shapes_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE runtime_shapes_testlib glgrade_rt_shapes glgrade_rt_image
                                        glgrade_rt_font)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

runtime_shapes_suite(runtime_shapes_test shapes_test.cpp)
runtime_shapes_suite(runtime_platonic_test platonic_test.cpp)
runtime_shapes_suite(runtime_teapot_test teapot_test.cpp)
runtime_shapes_suite(runtime_bmp_test bmp_test.cpp)
runtime_shapes_suite(runtime_sgi_test sgi_test.cpp)
runtime_shapes_suite(runtime_image_path_test image_path_test.cpp)
runtime_shapes_suite(runtime_font_test font_test.cpp)
target_compile_definitions(runtime_font_test PRIVATE GLGRADE_DEFAULT_FONT="${GLGRADE_DEFAULT_FONT}")
