/* Bare "gl.h", as some submissions include it. */
#include <GL/gl.h>
