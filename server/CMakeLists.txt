# The service: HTTP API, accounts, the durable queue and its workers, over SQLite or PostgreSQL.
# The library is what the tests start in-process; glgrade-server is `glgrade serve|worker|admin`.
find_package(SQLite3 REQUIRED)
pkg_check_modules(PQXX REQUIRED IMPORTED_TARGET libpqxx)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(glgrade_server STATIC
  db_common.cpp
  db_sqlite.cpp
  db_postgres.cpp
  store.cpp
  store_queue.cpp
  queue_pace.cpp
  auth.cpp
  catalog.cpp
  http.cpp
  metrics.cpp
  uploads.cpp
  worker.cpp
  api.cpp
  api_auth.cpp
  api_submissions.cpp
  api_courses.cpp
  api_rubrics.cpp
  slow_clients.cpp
  service.cpp
)
target_include_directories(glgrade_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}
  ${CMAKE_SOURCE_DIR}/harness)
target_link_libraries(glgrade_server PUBLIC glgrade_grade glgrade_sandbox SQLite::SQLite3
  PkgConfig::PQXX PkgConfig::SODIUM PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
target_compile_options(glgrade_server PRIVATE -Wall -Wextra)
target_compile_definitions(glgrade_server PRIVATE GLGRADE_SOURCE_WEB="${CMAKE_CURRENT_SOURCE_DIR}/web")

add_executable(glgrade-server main.cpp)
target_link_libraries(glgrade-server PRIVATE glgrade_server)
add_dependencies(glgrade-server glgrade_toolchain)
if(TARGET glgrade-vrml)
  add_dependencies(glgrade-server glgrade-vrml)
endif()
