/* MSVC's <io.h>: the POSIX calls it declares. */
#include <unistd.h>
