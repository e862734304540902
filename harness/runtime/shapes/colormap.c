/* The aux colour table and the colour-map functions. Our windows are always RGB (index mode is
 * not offered), where the original's colour-map calls have nothing to act on. */
#include <GL/glaux.h>

/* The 20 static colours of the Windows palette, in the order of the Microsoft aux table:
 * the dark colours 1-6, the greys and the four "reserved" UI colours 7-12, then the pure
 * colours the AUX_* names index. */
float auxRGBMap[20][3] = {
    {0.0f, 0.0f, 0.0f},    /* AUX_BLACK */
    {0.5f, 0.0f, 0.0f},    /* dark red */
    {0.0f, 0.5f, 0.0f},    /* dark green */
    {0.5f, 0.5f, 0.0f},    /* dark yellow */
    {0.0f, 0.0f, 0.5f},    /* dark blue */
    {0.5f, 0.0f, 0.5f},    /* dark magenta */
    {0.0f, 0.5f, 0.5f},    /* dark cyan */
    {0.75f, 0.75f, 0.75f}, /* light grey */
    {0.75f, 0.86f, 0.75f}, /* money green */
    {0.65f, 0.79f, 0.94f}, /* sky blue */
    {1.0f, 0.98f, 0.94f},  /* cream */
    {0.63f, 0.63f, 0.64f}, /* medium grey */
    {0.5f, 0.5f, 0.5f},    /* dark grey */
    {1.0f, 0.0f, 0.0f},    /* AUX_RED */
    {0.0f, 1.0f, 0.0f},    /* AUX_GREEN */
    {1.0f, 1.0f, 0.0f},    /* AUX_YELLOW */
    {0.0f, 0.0f, 1.0f},    /* AUX_BLUE */
    {1.0f, 0.0f, 1.0f},    /* AUX_MAGENTA */
    {0.0f, 1.0f, 1.0f},    /* AUX_CYAN */
    {1.0f, 1.0f, 1.0f},    /* AUX_WHITE */
};

/* An RGB window has no colour map. */
int APIENTRY auxGetColorMapSize(void) {
  return 0;
}

void APIENTRY auxSetOneColor(int index, float r, float g, float b) {
  (void)index;
  (void)r;
  (void)g;
  (void)b;
}

void APIENTRY auxSetFogRamp(int density, int startIndex) {
  (void)density;
  (void)startIndex;
}

void APIENTRY auxSetGreyRamp(void) {}

void APIENTRY auxSetRGBMap(int size, float* rgb) {
  (void)size;
  (void)rgb;
}
