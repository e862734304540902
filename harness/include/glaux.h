/* Bare "glaux.h", as some submissions include it. */
#include <GL/glaux.h>
