# The service under a deadline burst: run through bench_server.sh (see bench/README.md). It
# starts glgrade-server and its own PostgreSQL the way tests/server does, with that code.
add_executable(bench_server bench_server.cpp burst.cpp corpus.cpp)
target_link_libraries(bench_server PRIVATE glgrade_server_testing CLI11::CLI11)
target_include_directories(bench_server PRIVATE ${CMAKE_SOURCE_DIR}/tests/server)
add_dependencies(bench_server glgrade-server)
