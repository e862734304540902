/* MSVC's CRT base header. */
#include <stddef.h>
