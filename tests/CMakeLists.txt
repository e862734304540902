# Each test folder is owned by the stage it tests; they share GoogleTest and ctest.
include(GoogleTest)
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${dir})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT rel IN_LIST GLGRADE_SKIP)
    add_subdirectory(${dir})
  endif()
endforeach()
