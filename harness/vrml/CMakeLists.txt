# glgrade-vrml: renders a lab 1 VRML97 (or VRML 1.0) scene with Coin3D into an OSMesa context and
# reports frames over the results channel, like the GLAUX runner does for C programs.
#
# Debian's libCoin links GLVND (libOpenGL + libGLX). Nothing here opens an X display: the gl*
# calls Coin makes resolve to libOSMesa because the executable links it directly (it precedes
# libOpenGL in the global lookup scope), and the extension entry points Coin asks for through
# glXGetProcAddress[ARB] come from our exported definitions in gl_context.cpp.
find_library(COIN_LIBRARY NAMES Coin REQUIRED)
find_path(COIN_INCLUDE_DIR Inventor/SoDB.h REQUIRED)

add_library(glgrade_vrml STATIC
  gl_context.cpp
  scene.cpp
  summary.cpp
  player.cpp
)
target_include_directories(glgrade_vrml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(glgrade_vrml SYSTEM PUBLIC ${COIN_INCLUDE_DIR})
target_link_libraries(glgrade_vrml PUBLIC glgrade_script glgrade_common PkgConfig::OSMESA ${COIN_LIBRARY}
                                          nlohmann_json::nlohmann_json)
target_compile_options(glgrade_vrml PRIVATE -Wall -Wextra)

add_executable(glgrade-vrml main.cpp)
target_link_libraries(glgrade-vrml PRIVATE glgrade_vrml)
target_compile_options(glgrade-vrml PRIVATE -Wall -Wextra)
# Coin finds glXGetProcAddress[ARB] with dlsym on the process: ours must be in the dynamic
# symbol table, and the object defining them must be linked in even though nothing calls them.
target_link_options(glgrade-vrml PRIVATE
  -Wl,--export-dynamic-symbol=glXGetProcAddress
  -Wl,--export-dynamic-symbol=glXGetProcAddressARB
  -Wl,--undefined=glXGetProcAddressARB)
