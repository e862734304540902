// What a fork server would save (issue 12's throughput): the CPU of one run's GL part in a
// process started fresh (exec, libLLVM's relocation, the OSMesa context, one lit triangle at
// 500x500 with llvmpipe's JIT) against a child forked from a warm process that has made its
// context and drawn the same state before (its shader variants compiled), and against such a
// child drawing a state its parent never drew (one new variant to compile), and against a child
// forked from a process that has only loaded the libraries (no context yet: the child makes its
// own, as a zygote that keeps no Mesa state between students would). Medians of each child's own
// CPU (wait4), interleaved; ratios against the fresh process.
//   build/bench/forkserver/bench_fork_probe [N=21]   (run with LP_NUM_THREADS=0 GALLIVM_PERF=nopt,
//   the runner's environment)
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

static unsigned char frame[500 * 500 * 4];

static void make_context(void) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, frame, GL_UNSIGNED_BYTE, 500, 500)) {
    fprintf(stderr, "no OSMesa context\n");
    exit(1);
  }
}

static void draw(int blend) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  if (blend) glEnable(GL_BLEND);
  glBegin(GL_TRIANGLES);
  glNormal3f(0, 0, 1);
  glVertex3f(-1, -1, 0);
  glVertex3f(1, -1, 0);
  glVertex3f(0, 1, 0);
  glEnd();
  glFinish();
}

// The child's own CPU in ms; `how`: 0 exec a fresh process, 1 draw the parent's state, 2 a new
// one, 3 make a context and draw (the parent has none).
static double child_ms(int how) {
  const pid_t p = fork();
  if (p == 0) {
    if (how == 0) {
      execl("/proc/self/exe", "bench_fork_probe", "--child", (char*)0);
      _exit(127);
    }
    if (how == 3) make_context();
    draw(how == 2);
    _exit(0);
  }
  int status;
  struct rusage ru;
  if (wait4(p, &status, 0, &ru) != p || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fprintf(stderr, "a child failed\n");
    exit(1);
  }
  return (ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3 +
         (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e3;
}

static int by_value(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static double median(double* v, int n) {
  qsort(v, n, sizeof *v, by_value);
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

int main(int argc, char** argv) {
  if (argc > 1 && !strcmp(argv[1], "--child")) {
    make_context();
    draw(0);
    return 0;
  }
  const int n = argc > 1 ? atoi(argv[1]) : 21;
  if (n < 1 || n > 1000) {
    fprintf(stderr, "usage: bench_fork_probe [N=21] (1..1000)\n");
    return 2;
  }
  double* t[4];
  double* fresh_all = calloc(2 * n, sizeof(double));
  for (int k = 0; k < 4; ++k) t[k] = calloc(n, sizeof(double));
  for (int i = 0; i < n; ++i) {  // the parent with its libraries only
    fresh_all[i] = child_ms(0);
    t[3][i] = child_ms(3);
  }
  make_context();  // the warm parent: its context, and the state drawn once
  draw(0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) t[k][i] = child_ms(k);
  for (int i = 0; i < n; ++i) fresh_all[n + i] = t[0][i];
  const double fresh = median(fresh_all, 2 * n), cached = median(t[1], n),
               fresh_variant = median(t[2], n), own_context = median(t[3], n);
  printf("runs: %d (interleaved), CPU of each child, median\n", n);
  printf("%-58s %6.1f ms\n", "fresh process: start, context, one lit triangle (baseline)", fresh);
  printf("%-58s %6.1f ms   ratio %.2f\n", "forked from a warm process, the state it drew", cached,
         cached / fresh);
  printf("%-58s %6.1f ms   ratio %.2f\n", "forked from a warm process, a state it never drew",
         fresh_variant, fresh_variant / fresh);
  printf("%-58s %6.1f ms   ratio %.2f\n", "forked before any context: its own context, drawing",
         own_context, own_context / fresh);
  return 0;
}
