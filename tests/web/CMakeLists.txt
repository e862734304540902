# Browser tests of the pages (server/web/): node's test runner drives Debian's Chromium through
# playwright-core against a real `glgrade serve` per test file. scripts/setup.sh installs the
# exact npm packages of package-lock.json (npm ci); screenshots go to
# build/tests/web/web-artefacts/.
find_program(NODE node)
find_program(CHROMIUM chromium)
if(NOT NODE OR NOT CHROMIUM)
  message(WARNING "tests/web: node or chromium missing (scripts/packages.txt): no browser tests")
  return()
endif()
execute_process(COMMAND ${NODE} -p "process.versions.node.split('.')[0]"
  OUTPUT_VARIABLE node_major OUTPUT_STRIP_TRAILING_WHITESPACE)
if(node_major LESS 20)
  message(WARNING "tests/web: Node ${node_major} is older than playwright-core needs (20): no browser tests")
  return()
endif()

set(web_tests
  # ctest name                                  file
  "Web.StudentSubmitsWatchesAndReadsResult"     student.test.mjs
  "Web.OthersResultsStayPrivateAndTextIsText"   privacy.test.mjs
  "Web.BadInputIsRefusedInWords"                input.test.mjs
  "Web.InstructorTableRegradeExportsRubric"     instructor.test.mjs
  "Web.KeyboardOnlyAndEveryTextInBothLanguages" conventions.test.mjs
  "Web.AWaitingSubmissionShowsItsPlaceInTheQueue" queue.test.mjs
)
list(LENGTH web_tests n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET web_tests ${i} name)
  list(GET web_tests ${j} file)
  add_test(NAME ${name}
    COMMAND ${NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/${file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "GLGRADE_SERVER=$<TARGET_FILE:glgrade-server>;GLGRADE_CHROMIUM=${CHROMIUM};GLGRADE_WEB_ARTEFACTS=${CMAKE_CURRENT_BINARY_DIR}/web-artefacts"
    TIMEOUT 900
    # Each starts a server with grading workers and a browser: two at once on two cores.
    RESOURCE_LOCK glgrade_web_heavy
    LABELS web)
endforeach()
