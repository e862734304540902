find_package(OpenCV REQUIRED COMPONENTS core imgproc quality)

add_executable(compare_tests
  settings_test.cpp
  deviation_test.cpp
  ssim_test.cpp
  flip_test.cpp
  colour_test.cpp
  shape_test.cpp
  compare_test.cpp
  report_test.cpp
  filter_test.cpp
)
target_link_libraries(compare_tests PRIVATE glgrade_compare_core opencv_quality GTest::gtest_main)
gtest_discover_tests(compare_tests DISCOVERY_TIMEOUT 60)

# PNG files and the CLI (libpng); the tests write PNGs by hand with zlib.
pkg_check_modules(COMPARE_TEST_ZLIB REQUIRED IMPORTED_TARGET zlib)
add_executable(compare_io_tests cli_test.cpp image_io_test.cpp)
target_link_libraries(compare_io_tests PRIVATE glgrade_compare PkgConfig::COMPARE_TEST_ZLIB
                      GTest::gtest_main)
gtest_discover_tests(compare_io_tests DISCOVERY_TIMEOUT 60)
