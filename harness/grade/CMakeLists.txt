# Grading: rubrics parsed into typed structs, the pure grade function over run results, the
# reference-render cache, grade output (grade.json, feedback.md, evidence, Gradescope), and the
# check/bless logic. The CLI and the server link this.
find_package(OpenSSL REQUIRED)
add_library(glgrade_grade STATIC
  json_reader.cpp
  text.cpp
  digest.cpp
  conditions.cpp
  pitfalls.cpp
  rubric.cpp
  criterion_image.cpp
  criterion_behaviour.cpp
  criterion_trace.cpp
  steps_text.cpp
  grade.cpp
  output.cpp
  references.cpp
  kept_references.cpp
  pipeline.cpp
  stopped_start.cpp
  check.cpp
)
target_include_directories(glgrade_grade PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/harness)
target_link_libraries(glgrade_grade PUBLIC glgrade_run glgrade_compare nlohmann_json::nlohmann_json
  PRIVATE OpenSSL::Crypto)
target_compile_options(glgrade_grade PRIVATE -Wall -Wextra)
target_compile_definitions(glgrade_grade PRIVATE GLGRADE_SOURCE_RUBRICS="${CMAKE_SOURCE_DIR}/rubrics")
