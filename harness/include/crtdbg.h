/* MSVC debug CRT: assertions and leak reports mean nothing here. */
#ifndef GLGRADE_CRTDBG_H
#define GLGRADE_CRTDBG_H
#define _ASSERT(x) ((void)0)
#define _ASSERTE(x) ((void)0)
#define _CrtSetDbgFlag(x) 0
#define _CrtDumpMemoryLeaks() 0
#endif
