add_library(glgrade_script STATIC script.cpp)
target_include_directories(glgrade_script PUBLIC ${CMAKE_SOURCE_DIR}/harness)
target_link_libraries(glgrade_script PUBLIC nlohmann_json::nlohmann_json)
