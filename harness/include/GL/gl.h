/* <GL/gl.h> as Visual C's Windows SDK gave it: OpenGL 1.1 (Mesa's header, which also has 1.2
 * and 1.3) without <GL/glext.h>, plus the extension tokens the Windows header defined. A program
 * that wants more includes <GL/glext.h> itself, as it had to on Windows. Leaving glext.h out
 * also halves the precompiled prefix header (5 MiB instead of 9), which every compile loads. */
#ifndef GLGRADE_GL_H
#define GLGRADE_GL_H

#ifndef GL_GLEXT_LEGACY
#define GL_GLEXT_LEGACY 1
#endif
#include_next <GL/gl.h>

/* EXT_bgra */
#ifndef GL_BGR_EXT
#define GL_BGR_EXT 0x80E0
#define GL_BGRA_EXT 0x80E1
#endif

/* EXT_vertex_array: the same values as the OpenGL 1.1 names. */
#ifndef GL_VERTEX_ARRAY_EXT
#define GL_VERTEX_ARRAY_EXT 0x8074
#define GL_NORMAL_ARRAY_EXT 0x8075
#define GL_COLOR_ARRAY_EXT 0x8076
#define GL_INDEX_ARRAY_EXT 0x8077
#define GL_TEXTURE_COORD_ARRAY_EXT 0x8078
#define GL_EDGE_FLAG_ARRAY_EXT 0x8079
#endif

/* EXT_paletted_texture */
#ifndef GL_COLOR_INDEX1_EXT
#define GL_COLOR_INDEX1_EXT 0x80E2
#define GL_COLOR_INDEX2_EXT 0x80E3
#define GL_COLOR_INDEX4_EXT 0x80E4
#define GL_COLOR_INDEX8_EXT 0x80E5
#define GL_COLOR_INDEX12_EXT 0x80E6
#define GL_COLOR_INDEX16_EXT 0x80E7
#define GL_COLOR_TABLE_FORMAT_EXT 0x80D8
#define GL_COLOR_TABLE_WIDTH_EXT 0x80D9
#endif

/* WIN_draw_range_elements, WIN_phong_shading, WIN_specular_fog */
#define GL_MAX_ELEMENTS_VERTICES_WIN 0x80E8
#define GL_MAX_ELEMENTS_INDICES_WIN 0x80E9
#define GL_PHONG_WIN 0x80EA
#define GL_PHONG_HINT_WIN 0x80EB
#define GL_FOG_SPECULAR_TEXTURE_WIN 0x80EC

#endif /* GLGRADE_GL_H */
