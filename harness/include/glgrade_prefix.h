/* Force-included before every student file (and precompiled, so it costs nothing): what Visual
 * C made visible without an #include, so that strlen/malloc/printf work without their headers,
 * and the GL, GLU and GLAUX declarations. */
#ifndef GLGRADE_PREFIX_H
#define GLGRADE_PREFIX_H
#include <windows.h>
#include <assert.h>
#include <ctype.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glaux.h>
#endif
