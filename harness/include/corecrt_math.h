/* MSVC's split of <math.h>. */
#include <math.h>
