# The run stage (host side): staging, the two sandboxed steps, reading results, run.json.
find_package(OpenSSL REQUIRED)

add_library(glgrade_run STATIC image_file.cpp install.cpp pool.cpp report.cpp results.cpp run.cpp shader_db.cpp shared_build.cpp staging.cpp steps.cpp)
target_include_directories(glgrade_run PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/harness)
target_link_libraries(glgrade_run PUBLIC glgrade_build glgrade_script glgrade_sandbox glgrade_common
  nlohmann_json::nlohmann_json PRIVATE glgrade_compare OpenSSL::Crypto)
if(TARGET glgrade-vrml)
  set(vrml_renderer $<TARGET_FILE:glgrade-vrml>)
else()
  set(vrml_renderer "")
endif()
target_compile_definitions(glgrade_run PRIVATE
  GLGRADE_BUILD_RUNTIME_DIR="${CMAKE_BINARY_DIR}/runtime"
  GLGRADE_SOURCE_INCLUDE_DIR="${GLGRADE_INCLUDE_DIR}"
  GLGRADE_BUILD_VRML_RENDERER="${vrml_renderer}")
add_dependencies(glgrade_run glgrade_toolchain)
