/* GLAUX for glgrade: the Microsoft aux API (Platform SDK glaux.h values), implemented headlessly
 * by harness/runtime on OSMesa. Student programs include this unmodified. */
#ifndef GLGRADE_GLAUX_H
#define GLGRADE_GLAUX_H

#include <windows.h>
#include <GL/gl.h>
#include <GL/glu.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Display mode bits. AUX_DEPTH is AUX_DEPTH16 as in the Microsoft header (Mesa's says 32). */
#define AUX_RGB 0
#define AUX_RGBA AUX_RGB
#define AUX_INDEX 1
#define AUX_SINGLE 0
#define AUX_DOUBLE 2
#define AUX_DIRECT 0
#define AUX_INDIRECT 4
#define AUX_ACCUM 8
#define AUX_ALPHA 16
#define AUX_DEPTH24 32
#define AUX_STENCIL 64
#define AUX_AUX 128
#define AUX_DEPTH16 256
#define AUX_FIXED_332_PAL 512
#define AUX_DEPTH AUX_DEPTH16

#define AUX_WIND_IS_RGB(x) (((x)&AUX_INDEX) == 0)
#define AUX_WIND_IS_INDEX(x) (((x)&AUX_INDEX) != 0)
#define AUX_WIND_IS_SINGLE(x) (((x)&AUX_DOUBLE) == 0)
#define AUX_WIND_IS_DOUBLE(x) (((x)&AUX_DOUBLE) != 0)
#define AUX_WIND_IS_INDIRECT(x) (((x)&AUX_INDIRECT) != 0)
#define AUX_WIND_IS_DIRECT(x) (((x)&AUX_INDIRECT) == 0)
#define AUX_WIND_HAS_ACCUM(x) (((x)&AUX_ACCUM) != 0)
#define AUX_WIND_HAS_ALPHA(x) (((x)&AUX_ALPHA) != 0)
#define AUX_WIND_HAS_DEPTH(x) (((x) & (AUX_DEPTH24 | AUX_DEPTH16)) != 0)
#define AUX_WIND_HAS_STENCIL(x) (((x)&AUX_STENCIL) != 0)
#define AUX_WIND_USES_FIXED_332_PAL(x) (((x)&AUX_FIXED_332_PAL) != 0)

/* Event types and record. */
#define AUX_EXPOSE 1
#define AUX_CONFIG 2
#define AUX_DRAW 4
#define AUX_KEYEVENT 8
#define AUX_MOUSEDOWN 16
#define AUX_MOUSEUP 32
#define AUX_MOUSELOC 64

#define AUX_WINDOWX 0
#define AUX_WINDOWY 1
#define AUX_MOUSEX 0
#define AUX_MOUSEY 1
#define AUX_MOUSESTATUS 3
#define AUX_KEY 0
#define AUX_KEYSTATUS 1

#define AUX_LEFTBUTTON 1
#define AUX_RIGHTBUTTON 2
#define AUX_MIDDLEBUTTON 4
#define AUX_SHIFT 1
#define AUX_CONTROL 2

/* Keys: Windows virtual-key codes for the specials, ASCII for the rest. */
#define AUX_RETURN 0x0D
#define AUX_ESCAPE 0x1B
#define AUX_SPACE 0x20
#define AUX_LEFT 0x25
#define AUX_UP 0x26
#define AUX_RIGHT 0x27
#define AUX_DOWN 0x28
#define AUX_A 'A'
#define AUX_B 'B'
#define AUX_C 'C'
#define AUX_D 'D'
#define AUX_E 'E'
#define AUX_F 'F'
#define AUX_G 'G'
#define AUX_H 'H'
#define AUX_I 'I'
#define AUX_J 'J'
#define AUX_K 'K'
#define AUX_L 'L'
#define AUX_M 'M'
#define AUX_N 'N'
#define AUX_O 'O'
#define AUX_P 'P'
#define AUX_Q 'Q'
#define AUX_R 'R'
#define AUX_S 'S'
#define AUX_T 'T'
#define AUX_U 'U'
#define AUX_V 'V'
#define AUX_W 'W'
#define AUX_X 'X'
#define AUX_Y 'Y'
#define AUX_Z 'Z'
#define AUX_a 'a'
#define AUX_b 'b'
#define AUX_c 'c'
#define AUX_d 'd'
#define AUX_e 'e'
#define AUX_f 'f'
#define AUX_g 'g'
#define AUX_h 'h'
#define AUX_i 'i'
#define AUX_j 'j'
#define AUX_k 'k'
#define AUX_l 'l'
#define AUX_m 'm'
#define AUX_n 'n'
#define AUX_o 'o'
#define AUX_p 'p'
#define AUX_q 'q'
#define AUX_r 'r'
#define AUX_s 's'
#define AUX_t 't'
#define AUX_u 'u'
#define AUX_v 'v'
#define AUX_w 'w'
#define AUX_x 'x'
#define AUX_y 'y'
#define AUX_z 'z'
#define AUX_0 '0'
#define AUX_1 '1'
#define AUX_2 '2'
#define AUX_3 '3'
#define AUX_4 '4'
#define AUX_5 '5'
#define AUX_6 '6'
#define AUX_7 '7'
#define AUX_8 '8'
#define AUX_9 '9'

/* Colour map kinds and colour indices into auxRGBMap. */
#define AUX_FD 1
#define AUX_COLORMAP 3
#define AUX_GREYSCALEMAP 4
#define AUX_FOGMAP 5
#define AUX_ONECOLOR 6

#define AUX_BLACK 0
#define AUX_RED 13
#define AUX_GREEN 14
#define AUX_YELLOW 15
#define AUX_BLUE 16
#define AUX_MAGENTA 17
#define AUX_CYAN 18
#define AUX_WHITE 19

extern float auxRGBMap[20][3];

#define AUX_SETCOLOR(x, y)                  \
  (AUX_WIND_IS_RGB((x)) ? glColor3fv(auxRGBMap[(y)]) : glIndexf((GLfloat)(y)))

/* Display-mode policy. */
#define AUX_USE_ID 1
#define AUX_EXACT_MATCH 2
#define AUX_MINIMUM_CRITERIA 3

typedef struct _AUX_EVENTREC {
  GLint event;
  GLint data[4];
} AUX_EVENTREC;

typedef struct _AUX_RGBImageRec {
  GLint sizeX, sizeY;
  unsigned char* data;
} AUX_RGBImageRec;

typedef void(CALLBACK* AUXMAINPROC)(void);
typedef void(CALLBACK* AUXEXPOSEPROC)(int, int);
typedef void(CALLBACK* AUXRESHAPEPROC)(GLsizei, GLsizei);
typedef void(CALLBACK* AUXIDLEPROC)(void);
typedef void(CALLBACK* AUXKEYPROC)(void);
typedef void(CALLBACK* AUXMOUSEPROC)(AUX_EVENTREC*);

/* Window and event loop. */
void APIENTRY auxInitDisplayMode(GLenum mode);
void APIENTRY auxInitPosition(int x, int y, int width, int height);
GLenum APIENTRY auxInitWindowA(LPCSTR title);
GLenum APIENTRY auxInitWindowW(LPCWSTR title);
void APIENTRY auxCloseWindow(void);
void APIENTRY auxQuit(void);
void APIENTRY auxSwapBuffers(void);
void APIENTRY auxMainLoop(AUXMAINPROC display);
void APIENTRY auxExposeFunc(AUXEXPOSEPROC f);
void APIENTRY auxReshapeFunc(AUXRESHAPEPROC f);
void APIENTRY auxIdleFunc(AUXIDLEPROC f);
void APIENTRY auxKeyFunc(int key, AUXKEYPROC f);
void APIENTRY auxMouseFunc(int button, int mode, AUXMOUSEPROC f);
void APIENTRY auxGetMouseLoc(int* x, int* y);

HWND APIENTRY auxGetHWND(void);
HDC APIENTRY auxGetHDC(void);
HGLRC APIENTRY auxGetHGLRC(void);

GLenum APIENTRY auxInitDisplayModePolicy(GLenum policy);
GLenum APIENTRY auxInitDisplayModeID(GLint id);
GLenum APIENTRY auxGetDisplayModePolicy(void);
GLint APIENTRY auxGetDisplayModeID(void);
GLenum APIENTRY auxGetDisplayMode(void);

/* Colour maps (index mode only; no-ops in RGB). */
int APIENTRY auxGetColorMapSize(void);
void APIENTRY auxSetOneColor(int index, float r, float g, float b);
void APIENTRY auxSetFogRamp(int density, int startIndex);
void APIENTRY auxSetGreyRamp(void);
void APIENTRY auxSetRGBMap(int size, float* rgb);

/* Images and text. */
AUX_RGBImageRec* APIENTRY auxRGBImageLoadA(LPCSTR file);
AUX_RGBImageRec* APIENTRY auxRGBImageLoadW(LPCWSTR file);
AUX_RGBImageRec* APIENTRY auxDIBImageLoadA(LPCSTR file);
AUX_RGBImageRec* APIENTRY auxDIBImageLoadW(LPCWSTR file);
void APIENTRY auxCreateFont(void);
void APIENTRY auxDrawStrA(LPCSTR s);
void APIENTRY auxDrawStrW(LPCWSTR s);

#ifdef UNICODE
#define auxInitWindow auxInitWindowW
#define auxRGBImageLoad auxRGBImageLoadW
#define auxDIBImageLoad auxDIBImageLoadW
#define auxDrawStr auxDrawStrW
#else
#define auxInitWindow auxInitWindowA
#define auxRGBImageLoad auxRGBImageLoadA
#define auxDIBImageLoad auxDIBImageLoadA
#define auxDrawStr auxDrawStrA
#endif

/* Shapes. */
void APIENTRY auxWireSphere(GLdouble radius);
void APIENTRY auxSolidSphere(GLdouble radius);
void APIENTRY auxWireCube(GLdouble size);
void APIENTRY auxSolidCube(GLdouble size);
void APIENTRY auxWireBox(GLdouble width, GLdouble height, GLdouble depth);
void APIENTRY auxSolidBox(GLdouble width, GLdouble height, GLdouble depth);
void APIENTRY auxWireTorus(GLdouble innerRadius, GLdouble outerRadius);
void APIENTRY auxSolidTorus(GLdouble innerRadius, GLdouble outerRadius);
void APIENTRY auxWireCylinder(GLdouble radius, GLdouble height);
void APIENTRY auxSolidCylinder(GLdouble radius, GLdouble height);
void APIENTRY auxWireIcosahedron(GLdouble radius);
void APIENTRY auxSolidIcosahedron(GLdouble radius);
void APIENTRY auxWireOctahedron(GLdouble radius);
void APIENTRY auxSolidOctahedron(GLdouble radius);
void APIENTRY auxWireTetrahedron(GLdouble radius);
void APIENTRY auxSolidTetrahedron(GLdouble radius);
void APIENTRY auxWireDodecahedron(GLdouble radius);
void APIENTRY auxSolidDodecahedron(GLdouble radius);
void APIENTRY auxWireCone(GLdouble base, GLdouble height);
void APIENTRY auxSolidCone(GLdouble base, GLdouble height);
void APIENTRY auxWireTeapot(GLdouble size);
void APIENTRY auxSolidTeapot(GLdouble size);

#ifdef __cplusplus
}
#endif

#endif /* GLGRADE_GLAUX_H */
