find_package(OpenCV REQUIRED COMPONENTS core imgproc quality)
add_executable(compare_bench compare_bench.cpp scene.cpp)
target_link_libraries(compare_bench PRIVATE glgrade_compare opencv_quality)
# The end-to-end rows run the standalone CLI, and `glgrade compare` through the glgrade front
# (cli/), beside ImageMagick's `compare`.
target_compile_definitions(compare_bench PRIVATE GLGRADE_COMPARE_EXE="$<TARGET_FILE:glgrade-compare>"
                                                 GLGRADE_EXE="$<TARGET_FILE:glgrade>")
add_dependencies(compare_bench glgrade-compare glgrade)
