/* Console input for programs that wait for a key before closing: there is no console, so
 * every read answers at once (ESC) and no key is ever pending. */
#ifndef GLGRADE_CONIO_H
#define GLGRADE_CONIO_H
#include <stdio.h>
#ifdef __cplusplus
extern "C" {
#endif
int _getch(void);
int _getche(void);
int _kbhit(void);
#ifdef __cplusplus
}
#endif
#define getch _getch
#define getche _getche
#define kbhit _kbhit
#endif
