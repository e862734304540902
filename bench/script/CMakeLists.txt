# Parsing the largest script the bounds allow, against nlohmann's JSON parse of the same text.
add_executable(bench_script_parse parse_bench.cpp)
target_link_libraries(bench_script_parse PRIVATE glgrade_script)
