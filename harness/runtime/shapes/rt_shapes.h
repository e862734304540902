/* Hooks the runtime core calls around the GL context's lifetime. The shapes keep display-list
 * names per context; when the context is destroyed (or replaced) those names mean nothing, so
 * the core must call this before the next aux shape is drawn in a new context. */
#ifndef GLGRADE_RT_SHAPES_H
#define GLGRADE_RT_SHAPES_H
#ifdef __cplusplus
extern "C" {
#endif
void glgrade_rt_shapes_reset(void);
#ifdef __cplusplus
}
#endif
#endif
