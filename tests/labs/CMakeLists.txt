# Runs every program of reference_labs/ through `glgrade run` and checks what came back.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)

add_executable(labs_corpus_test labs_corpus_test.cpp contact_sheet.cpp pool_daemon_test.cpp)
target_link_libraries(labs_corpus_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json
                                               opencv_core opencv_imgcodecs opencv_imgproc)
target_include_directories(labs_corpus_test PRIVATE ${OpenCV_INCLUDE_DIRS})
# glgrade is defined in cli/, added after tests/; both names resolve at generate time.
target_compile_definitions(labs_corpus_test PRIVATE
  GLGRADE_BIN="$<TARGET_FILE:glgrade>"
  REFERENCE_LABS_DIR="${CMAKE_SOURCE_DIR}/reference_labs"
  TESTS_LABS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  # The contact sheet of every reference capture, kept after the tests to be looked at.
  CONTACT_SHEET_PNG="${CMAKE_CURRENT_BINARY_DIR}/reference_captures.png")
add_dependencies(labs_corpus_test glgrade)
# What `glgrade run` launches; those folders come before tests/, so TARGET checks work here.
foreach(t glgrade-runner glgrade_runtime glgrade-vrml)
  if(TARGET ${t})
    add_dependencies(labs_corpus_test ${t})
  endif()
endforeach()

gtest_discover_tests(labs_corpus_test
  DISCOVERY_TIMEOUT 60
  TEST_FILTER -ReferenceLabsContactSheet.*
  PROPERTIES TIMEOUT 180 LABELS labs)
# The contact sheet runs every reference program in one test: a minute here, several on a
# loaded machine.
add_test(NAME ReferenceLabsContactSheet.ShowsEveryCaptureOfEveryProgramLabelled
         COMMAND labs_corpus_test --gtest_filter=ReferenceLabsContactSheet.*)
set_tests_properties(ReferenceLabsContactSheet.ShowsEveryCaptureOfEveryProgramLabelled
                     PROPERTIES TIMEOUT 1200 LABELS labs)
