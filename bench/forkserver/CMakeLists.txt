# What a fork server of warm runners would save per run (bench/README.md). Not run by ctest.
add_executable(bench_fork_probe fork_probe.c)
target_link_libraries(bench_fork_probe PRIVATE PkgConfig::OSMESA)
