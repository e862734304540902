/* Visual C's precompiled-header stub: what its wizard puts in it. */
#ifndef GLGRADE_STDAFX_H
#define GLGRADE_STDAFX_H
#include <windows.h>
#include <stdio.h>
#include <stdlib.h>
#include <tchar.h>
#endif
