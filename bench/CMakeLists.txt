# Benchmarks are built but never run by ctest: they report medians and ratios (see bench/README.md).
file(GLOB bench_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${bench_dirs})
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${dir})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT rel IN_LIST GLGRADE_SKIP)
    add_subdirectory(${dir})
  endif()
endforeach()
