/* timeGetTime lives here on Windows; glgrade declares it in <windows.h>. */
#include <windows.h>
