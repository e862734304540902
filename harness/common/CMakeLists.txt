# Small helpers every stage shares (host, runner, renderers), with no dependencies of their own.
add_library(glgrade_common STATIC read_file.cpp file_names.cpp mesa_cache.cpp box_server.cpp
            descriptors.cpp)
target_include_directories(glgrade_common PUBLIC ${CMAKE_SOURCE_DIR}/harness)
