# The grading library: rubric parsing, every criterion kind on both sides of its thresholds,
# grade() over synthetic runs, the outputs; then the commands end to end on real runs.
add_executable(grade_tests
  rubric_test.cpp
  conditions_test.cpp
  behaviour_test.cpp
  image_criterion_test.cpp
  grade_test.cpp
  output_test.cpp
  submission_test.cpp
  shader_cache_test.cpp
  cpu_limit_test.cpp
  stopped_start_test.cpp
  load_run_test.cpp
  kept_references_test.cpp
  known_pngs_test.cpp
  fixtures.cpp
)
target_link_libraries(grade_tests PRIVATE glgrade_grade GTest::gtest_main)
gtest_discover_tests(grade_tests DISCOVERY_TIMEOUT 60)

# `glgrade grade|check|assignments` as a user runs them: exit codes, files written, messages.
add_executable(grade_command_tests command_test.cpp)
target_link_libraries(grade_command_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(grade_command_tests PRIVATE
  GLGRADE_BIN="$<TARGET_FILE:glgrade>"
  SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(grade_command_tests glgrade glgrade-grader)
gtest_discover_tests(grade_command_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# What CI runs on the course's material: every rubric, its reference, golden frames, variants.
add_test(NAME RubricsCheck.EveryAssignmentIsReadyToGrade
         COMMAND $<TARGET_FILE:glgrade> check --jobs 2 --rubrics ${CMAKE_SOURCE_DIR}/rubrics)
set_tests_properties(RubricsCheck.EveryAssignmentIsReadyToGrade PROPERTIES TIMEOUT 2400
                     ENVIRONMENT "GLGRADE_POOL=off")
