# The build's own guards: a test folder whose stage is missing fails the configure.
add_test(NAME CMakeGuards.TestFolderWithoutItsStageFailsTheConfigure
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/guard_configure -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/missing_stage.cmake)
set_tests_properties(CMakeGuards.TestFolderWithoutItsStageFailsTheConfigure PROPERTIES TIMEOUT 300)
