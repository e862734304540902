# Configures the project with a stage left out but its test folder kept: the configure must
# fail and say which test folder lacks its stage (such folders used to be dropped silently).
# harness/vrml for tests/vrml; harness/runtime for tests/runtime_shapes (tests/trace has the
# same guard, after it).
function(expect_refused skip message)
  file(REMOVE_RECURSE ${WORK_DIR})
  execute_process(
    COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR} -G ${GENERATOR} -DGLGRADE_SKIP=${skip}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  file(REMOVE_RECURSE ${WORK_DIR})
  if(rc EQUAL 0)
    message(FATAL_ERROR "the configure succeeded without ${skip}: its tests were dropped")
  endif()
  if(NOT err MATCHES "${message}")
    message(FATAL_ERROR "the configure without ${skip} failed, but not saying '${message}':\n${err}")
  endif()
  message(STATUS "without ${skip}, the configure refused as it should")
endfunction()

expect_refused(harness/vrml "tests/vrml needs glgrade-vrml")
expect_refused(harness/runtime "tests/runtime_shapes needs harness/runtime")
