/* Bare "glu.h", as some submissions include it. */
#include <GL/glu.h>
