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
)
target_link_libraries(compare_tests PRIVATE glgrade_compare_core opencv_quality GTest::gtest_main)
gtest_discover_tests(compare_tests DISCOVERY_TIMEOUT 60)

# File I/O and the CLI link OpenImageIO, whose start-up cost is kept out of the suite above.
add_executable(compare_io_tests cli_test.cpp)
target_link_libraries(compare_io_tests PRIVATE glgrade_compare GTest::gtest_main)
gtest_discover_tests(compare_io_tests DISCOVERY_TIMEOUT 60)
