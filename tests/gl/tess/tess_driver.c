/* Drives GLU's tessellator through a fixed set of polygons and prints every
 * callback it receives, one per line: the primitive types, the vertices (by
 * id and coordinates), edge flags, combine calls (their coordinates, weights
 * and the four source vertices) and errors. Built twice from this source,
 * against glint's GLU and against Mesa's libGLU, so that the test
 * (tess_compare_test.cpp) can compare the two streams case by case.
 *   tess_driver            all cases
 *   tess_driver NAME       one case */
#include <GL/glu.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  int id;
  GLdouble xyz[3];
} Vertex;

#define MAX_VERTICES 200000
static Vertex vertices[MAX_VERTICES];
static int vertex_count;

static Vertex* new_vertex(double x, double y, double z) {
  Vertex* v = &vertices[vertex_count];
  v->id = vertex_count++;
  v->xyz[0] = x;
  v->xyz[1] = y;
  v->xyz[2] = z;
  return v;
}

static void GLAPIENTRY on_begin(GLenum type) { printf("begin %u\n", type); }
static void GLAPIENTRY on_vertex(void* data) {
  const Vertex* v = (const Vertex*)data;
  printf("v %d %.17g %.17g %.17g\n", v->id, v->xyz[0], v->xyz[1], v->xyz[2]);
}
static void GLAPIENTRY on_end(void) { printf("end\n"); }
static void GLAPIENTRY on_edge_flag(GLboolean flag) { printf("flag %d\n", flag); }
static void GLAPIENTRY on_error(GLenum code) { printf("error %u\n", code); }
static void GLAPIENTRY on_combine(GLdouble coords[3], void* data[4], GLfloat weights[4], void** out) {
  Vertex* v = new_vertex(coords[0], coords[1], coords[2]);
  int i;
  printf("combine %d %.17g %.17g %.17g", v->id, coords[0], coords[1], coords[2]);
  for (i = 0; i < 4; ++i) printf(" %d:%.9g", data[i] != NULL ? ((Vertex*)data[i])->id : -1, weights[i]);
  printf("\n");
  *out = v;
}

/* The *_DATA forms print the polygon data they are given. */
static void GLAPIENTRY on_begin_data(GLenum type, void* polygon) { printf("begin %u [%s]\n", type, (char*)polygon); }
static void GLAPIENTRY on_vertex_data(void* data, void* polygon) {
  printf("[%s] ", (char*)polygon);
  on_vertex(data);
}
static void GLAPIENTRY on_end_data(void* polygon) { printf("end [%s]\n", (char*)polygon); }
static void GLAPIENTRY on_edge_flag_data(GLboolean flag, void* polygon) { printf("flag %d [%s]\n", flag, (char*)polygon); }
static void GLAPIENTRY on_error_data(GLenum code, void* polygon) { printf("error %u [%s]\n", code, (char*)polygon); }
static void GLAPIENTRY on_combine_data(GLdouble coords[3], void* data[4], GLfloat weights[4], void** out,
                                       void* polygon) {
  printf("[%s] ", (char*)polygon);
  on_combine(coords, data, weights, out);
}

enum { WITH_COMBINE = 1, WITH_EDGE_FLAG = 2, WITH_DATA = 4 };

static GLUtesselator* new_tess(int flags, GLenum winding, int boundary_only) {
  GLUtesselator* tess = gluNewTess();
  if (flags & WITH_DATA) {
    gluTessCallback(tess, GLU_TESS_BEGIN_DATA, (_GLUfuncptr)on_begin_data);
    gluTessCallback(tess, GLU_TESS_VERTEX_DATA, (_GLUfuncptr)on_vertex_data);
    gluTessCallback(tess, GLU_TESS_END_DATA, (_GLUfuncptr)on_end_data);
    gluTessCallback(tess, GLU_TESS_ERROR_DATA, (_GLUfuncptr)on_error_data);
    if (flags & WITH_COMBINE) gluTessCallback(tess, GLU_TESS_COMBINE_DATA, (_GLUfuncptr)on_combine_data);
    if (flags & WITH_EDGE_FLAG) gluTessCallback(tess, GLU_TESS_EDGE_FLAG_DATA, (_GLUfuncptr)on_edge_flag_data);
  } else {
    gluTessCallback(tess, GLU_TESS_BEGIN, (_GLUfuncptr)on_begin);
    gluTessCallback(tess, GLU_TESS_VERTEX, (_GLUfuncptr)on_vertex);
    gluTessCallback(tess, GLU_TESS_END, (_GLUfuncptr)on_end);
    gluTessCallback(tess, GLU_TESS_ERROR, (_GLUfuncptr)on_error);
    if (flags & WITH_COMBINE) gluTessCallback(tess, GLU_TESS_COMBINE, (_GLUfuncptr)on_combine);
    if (flags & WITH_EDGE_FLAG) gluTessCallback(tess, GLU_TESS_EDGE_FLAG, (_GLUfuncptr)on_edge_flag);
  }
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, winding);
  gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, boundary_only);
  return tess;
}

/* One polygon: contours given as counts followed by (x, y) pairs in the z=0 plane. */
static void tessellate(GLUtesselator* tess, void* polygon_data, int contours, const int* counts, const double* xy) {
  int c, i;
  gluTessBeginPolygon(tess, polygon_data);
  for (c = 0; c < contours; ++c) {
    gluTessBeginContour(tess);
    for (i = 0; i < counts[c]; ++i, xy += 2) {
      Vertex* v = new_vertex(xy[0], xy[1], 0);
      gluTessVertex(tess, v->xyz, v);
    }
    gluTessEndContour(tess);
  }
  gluTessEndPolygon(tess);
}

static const GLenum winding_rules[5] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                                        GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};

/* Every winding rule, filled and boundary-only, on one polygon. */
static void all_rules(int flags, int contours, const int* counts, const double* xy) {
  int r, boundary;
  for (boundary = 0; boundary < 2; ++boundary) {
    for (r = 0; r < 5; ++r) {
      GLUtesselator* tess = new_tess(flags, winding_rules[r], boundary);
      printf("rule %u boundary %d\n", winding_rules[r], boundary);
      tessellate(tess, "poly", contours, counts, xy);
      gluDeleteTess(tess);
    }
  }
}

static unsigned long long random_state;
static double random_unit(void) {
  random_state = random_state * 6364136223846793005ull + 1442695040888963407ull;
  return (double)(random_state >> 11) / 9007199254740992.0;
}

/* Simple polygons: a star of n vertices at random radii around a circle. */
static void random_star(int n, unsigned long long seed, double* xy) {
  int i;
  random_state = seed;
  for (i = 0; i < n; ++i) {
    const double angle = 6.283185307179586 * i / n;
    const double radius = 0.3 + random_unit();
    xy[2 * i] = radius * cos(angle);
    xy[2 * i + 1] = radius * sin(angle);
  }
}

static void case_convex(void) {
  static const int counts[] = {4};
  static const double square[] = {0, 0, 1, 0, 1, 1, 0, 1};
  static const int hex_counts[] = {6};
  static const double hexagon_cw[] = {0, 0, -1, 1, -1, 2, 0, 3, 1, 2, 1, 1};
  static const int tri_counts[] = {3};
  static const double triangle[] = {0, 0, 2, 0, 1, 2};
  all_rules(0, 1, counts, square);
  all_rules(0, 1, hex_counts, hexagon_cw);
  all_rules(0, 1, tri_counts, triangle);
}

static void case_concave(void) {
  static const int counts[] = {6};
  static const double l_shape[] = {0, 0, 3, 0, 3, 1, 1, 1, 1, 3, 0, 3};
  static const int arrow_counts[] = {4};
  static const double arrow[] = {0, 0, 2, 1, 4, 0, 2, 4};
  static const int comb_counts[] = {12};
  static const double comb[] = {0, 0, 7, 0, 7, 3, 6, 3, 6, 1, 4, 1, 4, 3, 3, 3, 3, 1, 1, 1, 1, 3, 0, 3};
  all_rules(0, 1, counts, l_shape);
  all_rules(0, 1, arrow_counts, arrow);
  all_rules(0, 1, comb_counts, comb);
}

static void case_star(void) {
  static const int counts[] = {5};
  static const double pentagram[] = {250, 50, 325, 200, 400, 50, 200, 150, 400, 150};
  all_rules(WITH_COMBINE, 1, counts, pentagram);
}

static void case_self_intersecting(void) {
  static const int counts[] = {4};
  static const double bowtie[] = {0, 0, 2, 2, 2, 0, 0, 2};
  static const int loop_counts[] = {8};
  static const double double_loop[] = {0, 0, 4, 0, 4, 4, 1, 4, 1, 1, 3, 1, 3, 3, 0, 3};
  all_rules(WITH_COMBINE, 1, counts, bowtie);
  all_rules(WITH_COMBINE, 1, loop_counts, double_loop);
}

static void case_no_combine(void) {
  static const int counts[] = {4};
  static const double bowtie[] = {0, 0, 2, 2, 2, 0, 0, 2};
  all_rules(0, 1, counts, bowtie);
}

static void case_holes(void) {
  static const int counts[] = {4, 4};
  static const double square_hole[] = {0, 0, 10, 0, 10, 10, 0, 10, 2, 2, 2, 8, 8, 8, 8, 2};
  static const double same_way[] = {0, 0, 10, 0, 10, 10, 0, 10, 2, 2, 8, 2, 8, 8, 2, 8};
  static const int nested_counts[] = {4, 4, 4};
  static const double nested[] = {0, 0, 12, 0, 12, 12, 0, 12, 2, 2, 10, 2, 10, 10, 2, 10, 4, 4, 8, 4, 8, 8, 4, 8};
  static const int overlap_counts[] = {4, 4};
  static const double overlap[] = {0, 0, 6, 0, 6, 6, 0, 6, 3, 3, 9, 3, 9, 9, 3, 9};
  all_rules(WITH_COMBINE, 2, counts, square_hole);
  all_rules(WITH_COMBINE, 2, counts, same_way);
  all_rules(WITH_COMBINE, 3, nested_counts, nested);
  all_rules(WITH_COMBINE, 2, overlap_counts, overlap);
}

static void case_degenerate(void) {
  static const int dup_counts[] = {7};
  static const double duplicates[] = {0, 0, 0, 0, 4, 0, 4, 4, 4, 4, 2, 2, 0, 4};
  static const int collinear_counts[] = {6};
  static const double collinear[] = {0, 0, 1, 0, 2, 0, 3, 0, 2, 0, 1, 0};
  static const int two_counts[] = {2, 3};
  static const double two[] = {0, 0, 1, 1, 0, 0, 1, 0, 0, 1};
  static const int point_counts[] = {4};
  static const double point[] = {1, 1, 1, 1, 1, 1, 1, 1};
  static const int touch_counts[] = {4, 4};
  static const double touching[] = {0, 0, 2, 0, 2, 2, 0, 2, 2, 2, 4, 2, 4, 4, 2, 4};
  static const int colinear_edge_counts[] = {7};
  static const double on_edge[] = {0, 0, 2, 0, 4, 0, 4, 2, 2, 0, 2, 3, 0, 3};
  all_rules(WITH_COMBINE, 1, dup_counts, duplicates);
  all_rules(WITH_COMBINE, 1, collinear_counts, collinear);
  all_rules(WITH_COMBINE, 2, two_counts, two);
  all_rules(WITH_COMBINE, 1, point_counts, point);
  all_rules(WITH_COMBINE, 2, touch_counts, touching);
  all_rules(WITH_COMBINE, 1, colinear_edge_counts, on_edge);
}

static void case_edge_flags(void) {
  static const int counts[] = {6};
  static const double l_shape[] = {0, 0, 3, 0, 3, 1, 1, 1, 1, 3, 0, 3};
  static const int hole_counts[] = {4, 4};
  static const double square_hole[] = {0, 0, 10, 0, 10, 10, 0, 10, 2, 2, 2, 8, 8, 8, 8, 2};
  static const int square_counts[] = {4};
  static const double square[] = {0, 0, 1, 0, 1, 1, 0, 1};
  all_rules(WITH_EDGE_FLAG, 1, counts, l_shape);
  all_rules(WITH_EDGE_FLAG | WITH_COMBINE, 2, hole_counts, square_hole);
  all_rules(WITH_EDGE_FLAG, 1, square_counts, square);
}

static void case_data_callbacks(void) {
  static const int counts[] = {5};
  static const double pentagram[] = {250, 50, 325, 200, 400, 50, 200, 150, 400, 150};
  static const int l_counts[] = {6};
  static const double l_shape[] = {0, 0, 3, 0, 3, 1, 1, 1, 1, 3, 0, 3};
  static const int bowtie_counts[] = {4};
  static const double bowtie[] = {0, 0, 2, 2, 2, 0, 0, 2};
  all_rules(WITH_DATA | WITH_COMBINE, 1, counts, pentagram);
  all_rules(WITH_DATA | WITH_EDGE_FLAG, 1, l_counts, l_shape);
  all_rules(WITH_DATA, 1, bowtie_counts, bowtie);
}

static void case_random_simple(void) {
  static double xy[2 * 400];
  int counts[1];
  unsigned long long seed;
  for (seed = 1; seed <= 12; ++seed) {
    counts[0] = 50 + (int)(seed * 29 % 350);
    random_star(counts[0], seed, xy);
    printf("seed %llu n %d\n", seed, counts[0]);
    all_rules(WITH_COMBINE, 1, counts, xy);
  }
}

static void case_random_intersecting(void) {
  static double xy[2 * 60];
  int counts[3];
  unsigned long long seed;
  int i;
  for (seed = 1; seed <= 20; ++seed) {
    random_state = seed * 7919;
    counts[0] = 3 + (int)(random_unit() * 20);
    counts[1] = 3 + (int)(random_unit() * 15);
    counts[2] = 3 + (int)(random_unit() * 10);
    for (i = 0; i < 2 * (counts[0] + counts[1] + counts[2]); ++i) xy[i] = (double)(int)(random_unit() * 64) / 8;
    printf("seed %llu\n", seed);
    all_rules(WITH_COMBINE, seed % 2 ? 1 : 3, counts, xy);
  }
}

/* A polygon in a tilted plane, with and without a given normal. */
static void case_normals(void) {
  static const double pts[][3] = {{0, 0, 0}, {2, 0, 1}, {2, 2, 3}, {1, 1, 1.5}, {0, 2, 2}};
  const double normals[][3] = {{0, 0, 0}, {0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, -1, 1}};
  int n, i;
  for (n = 0; n < 5; ++n) {
    GLUtesselator* tess = new_tess(0, GLU_TESS_WINDING_ODD, 0);
    printf("normal %g %g %g\n", normals[n][0], normals[n][1], normals[n][2]);
    gluTessNormal(tess, normals[n][0], normals[n][1], normals[n][2]);
    gluTessBeginPolygon(tess, NULL);
    gluTessBeginContour(tess);
    for (i = 0; i < 5; ++i) {
      Vertex* v = new_vertex(pts[i][0], pts[i][1], pts[i][2]);
      gluTessVertex(tess, v->xyz, v);
    }
    gluTessEndContour(tess);
    gluTessEndPolygon(tess);
    gluDeleteTess(tess);
  }
}

/* The GLU 1.0 calls, and calls out of order (libtess reports and repairs them). */
static void case_errors(void) {
  GLUtesselator* tess = new_tess(0, GLU_TESS_WINDING_ODD, 0);
  GLdouble value = -1;
  Vertex* v;
  int i;
  static const double square[] = {0, 0, 1, 0, 1, 1, 0, 1};
  printf("old api\n");
  gluBeginPolygon(tess);
  for (i = 0; i < 4; ++i) {
    v = new_vertex(square[2 * i], square[2 * i + 1], 0);
    gluTessVertex(tess, v->xyz, v);
  }
  gluNextContour(tess, GLU_INTERIOR);
  for (i = 0; i < 4; ++i) {
    v = new_vertex(square[2 * i] / 2 + 0.25, square[2 * i + 1] / 2 + 0.25, 0);
    gluTessVertex(tess, v->xyz, v);
  }
  gluEndPolygon(tess);
  printf("vertex without begin\n");
  v = new_vertex(0, 0, 0);
  gluTessVertex(tess, v->xyz, v);
  gluTessEndPolygon(tess);
  printf("contour without polygon\n");
  gluTessBeginContour(tess);
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
  printf("end polygon in contour\n");
  gluTessBeginPolygon(tess, NULL);
  gluTessBeginContour(tess);
  for (i = 0; i < 4; ++i) {
    v = new_vertex(square[2 * i], square[2 * i + 1], 0);
    gluTessVertex(tess, v->xyz, v);
  }
  gluTessEndPolygon(tess);
  printf("begin polygon twice\n");
  gluTessBeginPolygon(tess, NULL);
  gluTessBeginPolygon(tess, NULL);
  gluTessEndPolygon(tess);
  printf("end contour without begin\n");
  gluTessBeginPolygon(tess, NULL);
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
  printf("coordinate too large\n");
  gluTessBeginPolygon(tess, NULL);
  gluTessBeginContour(tess);
  v = new_vertex(0, 0, 0);
  gluTessVertex(tess, v->xyz, v);
  v = new_vertex(1e200, 0, 0);
  gluTessVertex(tess, v->xyz, v);
  v = new_vertex(0, -1e300, 0);
  gluTessVertex(tess, v->xyz, v);
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
  printf("properties\n");
  gluTessProperty(tess, GLU_TESS_TOLERANCE, 2.0);
  gluTessProperty(tess, GLU_TESS_TOLERANCE, 0.25);
  gluGetTessProperty(tess, GLU_TESS_TOLERANCE, &value);
  printf("tolerance %g\n", value);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, 100131.5);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NEGATIVE);
  gluGetTessProperty(tess, GLU_TESS_WINDING_RULE, &value);
  printf("winding %g\n", value);
  gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, 1);
  gluGetTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, &value);
  printf("boundary %g\n", value);
  gluTessProperty(tess, 12345, 1);
  gluGetTessProperty(tess, 12345, &value);
  printf("unknown %g\n", value);
  gluTessCallback(tess, 12345, NULL);
  printf("delete in polygon\n");
  gluTessBeginPolygon(tess, NULL);
  gluTessBeginContour(tess);
  gluDeleteTess(tess);
}

/* A contour far longer than the cache holds. */
static void case_large(void) {
  static double xy[2 * 5000];
  int counts[1] = {5000};
  random_star(counts[0], 99, xy);
  all_rules(WITH_COMBINE, 1, counts, xy);
}

/* Many edges across the sweep line at once: a comb of horizontal teeth, and
 * random contours crossing each other thousands of times. */
static void case_busy_sweep(void) {
  static double xy[2 * 4000];
  int counts[3];
  int i, teeth = 400;
  double* p = xy;
  /* The spine on the left, the teeth pointing right. */
  *p++ = 0, *p++ = 0;
  for (i = 0; i < teeth; ++i) {
    *p++ = 100 + (i % 7), *p++ = 2.0 * i;
    *p++ = 100 + (i % 5), *p++ = 2.0 * i + 1;
    *p++ = 1, *p++ = 2.0 * i + 1;
    *p++ = 1, *p++ = 2.0 * i + 2;
  }
  *p++ = 0, *p++ = 2.0 * teeth;
  counts[0] = 2 + 4 * teeth;
  all_rules(WITH_COMBINE, 1, counts, xy);
  random_state = 4242;
  counts[0] = counts[1] = counts[2] = 40;
  for (i = 0; i < 2 * 120; ++i) xy[i] = random_unit() * 100;
  all_rules(WITH_COMBINE, 3, counts, xy);
}

/* Small random polygons on a coarse grid: coincident vertices, edges along
 * edges and through vertices, zero-area loops, everything degenerate, under
 * a random rule, boundary-only or with edge flags. */
static void case_grid_degenerate(void) {
  static double xy[2 * 48];
  int counts[4];
  unsigned long long seed;
  int c, i;
  for (seed = 1; seed <= 2000; ++seed) {
    int grid, contours, flags, boundary, total = 0;
    GLenum rule;
    GLUtesselator* tess;
    random_state = seed;
    grid = 2 + (int)(random_unit() * 6);
    contours = 1 + (int)(random_unit() * 4);
    rule = winding_rules[(int)(random_unit() * 5)];
    boundary = random_unit() < 0.25;
    flags = WITH_COMBINE | (random_unit() < 0.3 ? WITH_EDGE_FLAG : 0);
    for (c = 0; c < contours; ++c) {
      counts[c] = 1 + (int)(random_unit() * 12);
      for (i = 0; i < counts[c]; ++i, ++total) {
        xy[2 * total] = (int)(random_unit() * grid) + (random_unit() < 0.2 ? 0.5 : 0.0);
        xy[2 * total + 1] = (int)(random_unit() * grid);
      }
    }
    printf("seed %llu rule %u boundary %d\n", seed, rule, boundary);
    tess = new_tess(flags, rule, boundary);
    tessellate(tess, "grid", contours, counts, xy);
    gluDeleteTess(tess);
  }
}

static const struct {
  const char* name;
  void (*run)(void);
} cases[] = {
    {"convex", case_convex},
    {"concave", case_concave},
    {"star", case_star},
    {"self_intersecting", case_self_intersecting},
    {"no_combine", case_no_combine},
    {"holes", case_holes},
    {"degenerate", case_degenerate},
    {"edge_flags", case_edge_flags},
    {"data_callbacks", case_data_callbacks},
    {"random_simple", case_random_simple},
    {"random_intersecting", case_random_intersecting},
    {"normals", case_normals},
    {"errors", case_errors},
    {"large", case_large},
    {"busy_sweep", case_busy_sweep},
    {"grid_degenerate", case_grid_degenerate},
};

int main(int argc, char** argv) {
  size_t i;
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    if (argc > 1 && strcmp(argv[1], cases[i].name) != 0) continue;
    vertex_count = 0;
    printf("case %s\n", cases[i].name);
    cases[i].run();
  }
  return 0;
}
