# auxCreateFont / auxDrawStr with FreeType. The font is a Debian file the sandbox binds at the
# same path; GLGRADE_FONT in the environment overrides it at run time.
find_package(Freetype REQUIRED)
set(GLGRADE_DEFAULT_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
    CACHE FILEPATH "Font auxDrawStr uses unless GLGRADE_FONT is set (fonts-dejavu-core)")

add_library(glgrade_rt_font OBJECT font.cpp)
target_include_directories(glgrade_rt_font
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../../include ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(glgrade_rt_font PRIVATE GLGRADE_DEFAULT_FONT="${GLGRADE_DEFAULT_FONT}")
target_link_libraries(glgrade_rt_font PUBLIC Freetype::Freetype PkgConfig::OSMESA)
target_compile_options(glgrade_rt_font PRIVATE -Wall -Wextra)
