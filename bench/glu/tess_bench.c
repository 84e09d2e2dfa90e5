/* Tessellation speed: one kind of polygon, tessellated REPEAT times, with
 * vertex and combine callbacks that only count; prints the best time.
 *   tess_bench SHAPE VERTICES REPEAT
 * SHAPE: circle (convex), star (random radii, half the vertices reflex),
 * holes (a square with a grid of square holes, VERTICES/4 of them), or
 * tangle (three random contours crossing each other VERTICES^2/9 times or so). */
#include <GL/glu.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static long emitted, combined;
static double* extra;

static void GLAPIENTRY on_vertex(void* data) {
  (void)data;
  ++emitted;
}
static void GLAPIENTRY on_combine(GLdouble c[3], void* d[4], GLfloat w[4], void** out) {
  (void)d;
  (void)w;
  extra[0] = c[0];
  *out = extra;
  ++combined;
}

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char** argv) {
  const char* shape = argc > 1 ? argv[1] : "star";
  const int n = argc > 2 ? atoi(argv[2]) : 10000;
  const int repeat = argc > 3 ? atoi(argv[3]) : 5;
  double* p = malloc(sizeof(double) * 3 * (size_t)(n + 8));
  int* counts = malloc(sizeof(int) * (size_t)(n + 2));
  int contours = 0, i, c, r;
  unsigned long long state = 12345;
  double best = 1e30;
  GLUtesselator* tess = gluNewTess();
  extra = malloc(sizeof(double) * 3);
  if (strcmp(shape, "holes") == 0) {
    const int side = (int)sqrt((double)(n / 4));
    double* q = p;
    q[0] = 0, q[1] = 0, q[3] = side, q[4] = 0, q[6] = side, q[7] = side, q[9] = 0, q[10] = side;
    q += 12;
    counts[contours++] = 4;
    for (i = 0; i < side; ++i)
      for (c = 0; c < side; ++c, q += 12) {
        q[0] = i + 0.25, q[1] = c + 0.25, q[3] = i + 0.25, q[4] = c + 0.75;
        q[6] = i + 0.75, q[7] = c + 0.75, q[9] = i + 0.75, q[10] = c + 0.25;
        q[2] = q[5] = q[8] = q[11] = 0;
        counts[contours++] = 4;
      }
  } else {
    for (i = 0; i < n; ++i) {
      double radius = 1, angle = 6.283185307179586 * i / n;
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      if (strcmp(shape, "star") == 0) radius = 0.5 + (double)(state >> 11) / 9007199254740992.0;
      p[3 * i] = radius * cos(angle);
      p[3 * i + 1] = radius * sin(angle);
      if (strcmp(shape, "tangle") == 0) {
        p[3 * i] = (double)(state >> 11) / 9007199254740992.0;
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        p[3 * i + 1] = (double)(state >> 11) / 9007199254740992.0;
      }
      p[3 * i + 2] = 0;
    }
    if (strcmp(shape, "tangle") == 0) {
      counts[contours++] = n / 3;
      counts[contours++] = n / 3;
      counts[contours++] = n - 2 * (n / 3);
    } else {
      counts[contours++] = n;
    }
  }
  gluTessCallback(tess, GLU_TESS_VERTEX, (_GLUfuncptr)on_vertex);
  gluTessCallback(tess, GLU_TESS_COMBINE, (_GLUfuncptr)on_combine);
  for (r = 0; r < repeat; ++r) {
    const double start = now();
    double* q = p;
    emitted = combined = 0;
    gluTessBeginPolygon(tess, NULL);
    for (c = 0; c < contours; ++c) {
      gluTessBeginContour(tess);
      for (i = 0; i < counts[c]; ++i, q += 3) gluTessVertex(tess, q, q);
      gluTessEndContour(tess);
    }
    gluTessEndPolygon(tess);
    if (now() - start < best) best = now() - start;
  }
  printf("shape=%s vertices=%d emitted=%ld combined=%ld seconds=%.6f\n", shape, n, emitted, combined, best);
  gluDeleteTess(tess);
  free(p);
  free(counts);
  free(extra);
  return 0;
}
