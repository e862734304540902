# The service over real HTTP on loopback, on SQLite and on a PostgreSQL the tests start
# themselves (temp_postgres.cpp): the queue's rules, every endpoint and role boundary, bad
# input, and kill -9 of a worker and of the server.
add_library(glgrade_server_testing STATIC service_fixture.cpp temp_postgres.cpp)
target_link_libraries(glgrade_server_testing PUBLIC glgrade_server GTest::gtest)
target_compile_definitions(glgrade_server_testing PUBLIC
  GLGRADE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GLGRADE_SERVER_BIN="$<TARGET_FILE:glgrade-server>")

foreach(t queue api bad_input fault)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.cpp)
    add_executable(server_${t}_test ${t}_test.cpp)
    target_link_libraries(server_${t}_test PRIVATE glgrade_server_testing GTest::gtest_main archive)
    add_dependencies(server_${t}_test glgrade-server)
    # One ctest entry per back end, not per test: each process starts its own PostgreSQL once
    # (initdb takes seconds) and every test of the binary shares it.
    foreach(backend sqlite postgresql)
      add_test(NAME server_${t}.${backend} COMMAND server_${t}_test --gtest_filter=*/${backend}:*_${backend}*)
      set_tests_properties(server_${t}.${backend} PROPERTIES LABELS server TIMEOUT 900)
    endforeach()
  endif()
endforeach()

# The SQLite back end's own behaviour (no HTTP, no PostgreSQL).
add_executable(server_sqlite_test sqlite_test.cpp)
target_link_libraries(server_sqlite_test PRIVATE glgrade_server_testing GTest::gtest_main)
add_test(NAME server_sqlite COMMAND server_sqlite_test)
set_tests_properties(server_sqlite PROPERTIES LABELS server TIMEOUT 300)

# How soon pages ask again about a submission (pure functions of the queue's pace).
add_executable(server_queue_pace_test queue_pace_test.cpp)
target_link_libraries(server_queue_pace_test PRIVATE glgrade_server GTest::gtest_main)
add_test(NAME server_queue_pace COMMAND server_queue_pace_test)
set_tests_properties(server_queue_pace PROPERTIES LABELS server TIMEOUT 60)
