/* The runtime core calls this when the GL context the font's display lists live in is
 * destroyed or replaced; the next auxDrawStr builds them again. */
#ifndef GLGRADE_RT_FONT_H
#define GLGRADE_RT_FONT_H
#ifdef __cplusplus
extern "C" {
#endif
void glgrade_rt_font_reset(void);
#ifdef __cplusplus
}
#endif
#endif
