/* Narrow-character <tchar.h> (the project default of Visual C without UNICODE). */
#ifndef GLGRADE_TCHAR_H
#define GLGRADE_TCHAR_H
#include <windows.h>
#include <stdio.h>
#include <string.h>
#define _T(x) x
#define _TEXT(x) x
#define TEXT(x) x
#define _TCHAR char
#define _tmain main
#define _tWinMain WinMain
#define _tprintf printf
#define _stprintf sprintf
#define _tcslen strlen
#define _tcscpy strcpy
#define _tcscmp strcmp
#endif
