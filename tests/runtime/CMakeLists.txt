pkg_check_modules(OIIO_TEST REQUIRED IMPORTED_TARGET OpenImageIO)
add_executable(runtime_tests harness.cpp runtime_semantics_test.cpp headers_test.cpp
               virtual_time_test.cpp script_test.cpp build_stage_test.cpp renames_test.cpp results_test.cpp
               compilers_test.cpp pool_test.cpp file_names_test.cpp
               concurrent_runs_test.cpp shader_cache_test.cpp
               huge_pages_test.cpp work_dir_test.cpp
               served_test.cpp shared_build_test.cpp clear_test.cpp keep_png_test.cpp
               tcc_prefix_test.cpp shared_context_test.cpp)
target_include_directories(runtime_tests PRIVATE ${CMAKE_SOURCE_DIR}/harness ${CMAKE_SOURCE_DIR})
target_link_libraries(runtime_tests PRIVATE glgrade_run glgrade_build glgrade_script glgrade_compare
                      PkgConfig::OIIO_TEST GTest::gtest_main)
add_dependencies(runtime_tests glgrade_toolchain)
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
