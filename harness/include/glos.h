/* The course header: <windows.h> plus warning pragmas (which mean nothing to gcc). */
#ifndef GLGRADE_GLOS_H
#define GLGRADE_GLOS_H
#include <windows.h>
#endif
