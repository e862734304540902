/* Remarks the runtime makes about the program (a missing texture file, a bad argument): they go
 * to the host on the results channel as "log" messages and end up in run.json. */
#ifndef GLGRADE_RT_LOG_H
#define GLGRADE_RT_LOG_H
#ifdef __cplusplus
extern "C" {
#endif
void glgrade_rt_log(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
#ifdef __cplusplus
}
#endif
#endif
