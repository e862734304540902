# The call trace: __wrap_* functions for every GL, GLU and aux function, generated from the
# headers students compile against, plus the GL state snapshot.
#
# Both libraries are OBJECT libraries on purpose: nothing in the runner references the wrappers
# (only the student's .so does, at dlopen time), so from a static archive the linker would drop
# them. Link BOTH directly into the binary that exports them to the student's .so (the runtime
# shared library, or an executable with ENABLE_EXPORTS): object libraries do not bring in the
# objects of the object libraries they link to. glgrade::trace::unexported_wrappers() checks it.
# Whatever links glgrade_rt_trace must define glgrade_rt_on_flush (the runtime core does).

# The system interpreter: the build must not depend on a developer's Python setup.
find_program(GLGRADE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

set(_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(_generator ${CMAKE_CURRENT_SOURCE_DIR}/gen_wrappers.py)
set(_gl_h /usr/include/GL/gl.h)
set(_glu_h /usr/include/GL/glu.h)
get_filename_component(_include_dir ${CMAKE_CURRENT_SOURCE_DIR}/../../include ABSOLUTE)
set(_aux_h ${_include_dir}/GL/glaux.h)
set(GLGRADE_WRAP_RSP ${CMAKE_CURRENT_BINARY_DIR}/glgrade_wrap.rsp
    CACHE INTERNAL "Linker response file (--wrap=<f> per line) for the student's shared object")

set(_gen_outputs
    ${_gen_dir}/trace_table.h
    ${_gen_dir}/trace_wrap_gl.h
    ${_gen_dir}/trace_wrap_gl.cpp
    ${_gen_dir}/trace_wrap_aux.h
    ${_gen_dir}/trace_wrap_aux.cpp
    ${GLGRADE_WRAP_RSP})
add_custom_command(
  OUTPUT ${_gen_outputs}
  COMMAND ${GLGRADE_PYTHON3} ${_generator} --gl ${_gl_h} --glu ${_glu_h} --aux ${_aux_h}
          --out-dir ${_gen_dir} --rsp ${GLGRADE_WRAP_RSP}
  DEPENDS ${_generator} ${_gl_h} ${_glu_h} ${_aux_h}
  COMMENT "Generating GL/GLU/aux call-trace wrappers"
  VERBATIM)
add_custom_target(glgrade_wrap_rsp DEPENDS ${_gen_outputs})
set_target_properties(glgrade_wrap_rsp PROPERTIES GLGRADE_WRAP_RSP ${GLGRADE_WRAP_RSP})

add_library(glgrade_rt_trace OBJECT trace.cpp snapshot.cpp gl_names.cpp
                                    ${_gen_dir}/trace_wrap_gl.cpp)
add_dependencies(glgrade_rt_trace glgrade_wrap_rsp)
target_include_directories(glgrade_rt_trace PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${_gen_dir})
target_link_libraries(glgrade_rt_trace PUBLIC PkgConfig::OSMESA PkgConfig::GLU
                                              nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# The counters are bumped on every student GL call: keep them cheap even in Debug builds.
set_source_files_properties(${_gen_dir}/trace_wrap_gl.cpp ${_gen_dir}/trace_wrap_aux.cpp
                            PROPERTIES COMPILE_OPTIONS "-O2")

# Forwards to the aux runtime (harness/runtime), which must be linked into the same executable.
add_library(glgrade_rt_trace_aux OBJECT ${_gen_dir}/trace_wrap_aux.cpp)
add_dependencies(glgrade_rt_trace_aux glgrade_wrap_rsp)
target_include_directories(glgrade_rt_trace_aux PUBLIC ${_include_dir})
target_link_libraries(glgrade_rt_trace_aux PUBLIC glgrade_rt_trace)
