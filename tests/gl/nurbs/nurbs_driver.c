/* Drives GLU's NURBS tessellator (GLU_NURBS_TESSELLATOR mode) through a set
 * of trimmed bicubic patches and prints every callback, one per line:
 * "begin TYPE", "t S [T R Q]", "c R G B A" (or "c INDEX"), "n X Y Z",
 * "v X Y Z", "end", "error CODE". The map_* cases add texture coordinate,
 * colour and normal maps beside the vertex surface (or curve), and the
 * *_data ones take the _DATA callbacks, which print the same. The sampling
 * matrices are loaded by hand (the Programming Guide's trim.c view), so no
 * GL context is needed. Built twice from this source, against glint's GLU
 * and against Mesa's libGLU, so that nurbs_compare_test.cpp can compare the
 * two streams.
 *   nurbs_driver NAME [outline | outline_polygon]
 *   (GLU_DISPLAY_MODE GLU_OUTLINE_PATCH or GLU_OUTLINE_POLYGON) */
#include <GL/glu.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

static void GLAPIENTRY on_begin(GLenum type) { printf("begin %u\n", type); }
static void GLAPIENTRY on_vertex(GLfloat* v) { printf("v %.5f %.5f %.5f\n", v[0], v[1], v[2]); }
static void GLAPIENTRY on_normal(GLfloat* n) { printf("n %.4f %.4f %.4f\n", n[0], n[1], n[2]); }
static void GLAPIENTRY on_end(void) { printf("end\n"); }
static void GLAPIENTRY on_error(GLenum code) { printf("error %u\n", code); }

/* The components the case's texture and colour maps have: libnurbs hands over only those. */
static int texcoord_components = 2, color_components = 4;
static void print_values(const char* kind, const GLfloat* values, int count) {
  int k;
  printf("%s", kind);
  for (k = 0; k < count; ++k) printf(" %.5f", values[k]);
  printf("\n");
}
static void GLAPIENTRY on_texcoord(GLfloat* t) { print_values("t", t, texcoord_components); }
static void GLAPIENTRY on_color(GLfloat* c) { print_values("c", c, color_components); }

/* The _DATA callbacks print the same, and say so where the data is not the case's. */
static char user_data[] = "user data";
static void check_data(void* data) {
  if (data != user_data) printf("wrong data\n");
}
static void GLAPIENTRY on_begin_data(GLenum type, void* data) { check_data(data); on_begin(type); }
static void GLAPIENTRY on_vertex_data(GLfloat* v, void* data) { check_data(data); on_vertex(v); }
static void GLAPIENTRY on_normal_data(GLfloat* n, void* data) { check_data(data); on_normal(n); }
static void GLAPIENTRY on_texcoord_data(GLfloat* t, void* data) { check_data(data); on_texcoord(t); }
static void GLAPIENTRY on_color_data(GLfloat* c, void* data) { check_data(data); on_color(c); }
static void GLAPIENTRY on_end_data(void* data) { check_data(data); on_end(); }

/* Column-major a = a * b. */
static void multiply(GLfloat a[16], const GLfloat b[16]) {
  GLfloat out[16];
  int row, column, k;
  for (column = 0; column < 4; ++column)
    for (row = 0; row < 4; ++row) {
      GLfloat sum = 0;
      for (k = 0; k < 4; ++k) sum += a[k * 4 + row] * b[column * 4 + k];
      out[column * 4 + row] = sum;
    }
  memcpy(a, out, sizeof out);
}

/* trim.c's view: gluPerspective(45, 1, 3, 8) in a 500 x 500 viewport, the
 * patch at z = -5, turned 330 degrees about x and halved. */
static void load_trim_view(GLUnurbs* nurb) {
  const double f = 1 / tan(M_PI / 8), angle = 330 * M_PI / 180;
  GLfloat projection[16] = {0};
  GLfloat modelview[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1};
  const GLfloat rotation[16] = {1, 0, 0, 0, 0, (GLfloat)cos(angle), (GLfloat)sin(angle), 0,
                                0, (GLfloat)-sin(angle), (GLfloat)cos(angle), 0, 0, 0, 0, 1};
  const GLfloat scale[16] = {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 1};
  const GLint viewport[4] = {0, 0, 500, 500};
  projection[0] = projection[5] = (GLfloat)f;
  projection[10] = (8 + 3) / (3.0f - 8);
  projection[11] = -1;
  projection[14] = 2 * 8 * 3 / (3.0f - 8);
  multiply(modelview, rotation);
  multiply(modelview, scale);
  gluLoadSamplingMatrices(nurb, modelview, projection, viewport);
}

/* trim.c's hill: 4 x 4 control points from -3 to 3 in x and y. */
static GLfloat hill[4][4][3];
static void make_hill(void) {
  int u, v;
  for (u = 0; u < 4; ++u)
    for (v = 0; v < 4; ++v) {
      hill[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
      hill[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
      hill[u][v][2] = (u == 1 || u == 2) && (v == 1 || v == 2) ? 3.0f : -3.0f;
    }
}

static void pwl(GLUnurbs* nurb, GLfloat* points, int count) {
  gluBeginTrim(nurb);
  gluPwlCurve(nurb, count, points, 2, GLU_MAP1_TRIM_2);
  gluEndTrim(nurb);
}

static GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};

static void outer_boundary(GLUnurbs* nurb) {
  GLfloat edge[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  pwl(nurb, &edge[0][0], 5);
}

/* Bilinear maps over the unit square, each corner's values in a row: (u, v) = (0, 0), (0, 1), (1, 0), (1, 1). */
static GLfloat texture[4][2] = {{0, 0}, {0, 1}, {2, 0}, {2, 1}};
static GLfloat other_texture[4][2] = {{5, 5}, {5, 6}, {6, 5}, {6, 6}};
static GLfloat colors[4][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 0.5f}, {1, 1, 1, 0}};
static GLfloat normals[4][3] = {{0, 0, 2}, {0, 1, 1}, {1, 0, 1}, {-1, -1, 3}};
static GLfloat projective[4][4] = {{0, 0, 0, 1}, {0, 2, 0, 2}, {1, 0, 1, 1}, {2, 2, 1, 2}};
static GLfloat indices[4] = {0, 10, 20, 40};
static GLfloat linear_knots[4] = {0, 0, 1, 1};

static void bilinear(GLUnurbs* nurb, GLfloat* values, int components, GLenum type) {
  gluNurbsSurface(nurb, 4, linear_knots, 4, linear_knots, 2 * components, components, values, 2, 2, type);
}

/* The map_* cases: the hill (or the spans net) with other maps beside it, or a curve with them. */
static int map_case(GLUnurbs* nurb, const char* name) {
  if (strncmp(name, "map_curve", 9) == 0) {
    GLfloat curve[4][3] = {{-3, -3, 0}, {-1, 3, 2}, {1, -3, -2}, {3, 3, 0}};
    GLfloat curve_colors[2][4] = {{1, 0, 0, 1}, {0, 0.5f, 1, 0.25f}};
    GLfloat curve_texture[3][2] = {{0, 0}, {4, 1}, {1, 3}};
    GLfloat curve_normals[2][3] = {{0, 0, 1}, {1, 0, 0}};
    static GLfloat quadratic_knots[6] = {0, 0, 0, 1, 1, 1}, split_knots[5] = {0, 0, 0.3f, 1, 1};
    GLfloat split_colors[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    gluBeginCurve(nurb);
    gluNurbsCurve(nurb, 8, knots, 3, &curve[0][0], 4, GL_MAP1_VERTEX_3);
    if (strcmp(name, "map_curve_unknown_type") == 0) {
      gluNurbsCurve(nurb, 4, linear_knots, 4, &curve_colors[0][0], 2, GL_POINTS);
    } else if (strcmp(name, "map_curve_knots") == 0) {
      gluNurbsCurve(nurb, 5, split_knots, 4, &split_colors[0][0], 2, GL_MAP1_COLOR_4);
    } else {
      gluNurbsCurve(nurb, 4, linear_knots, 4, &curve_colors[0][0], 2, GL_MAP1_COLOR_4);
      gluNurbsCurve(nurb, 6, quadratic_knots, 2, &curve_texture[0][0], 3, GL_MAP1_TEXTURE_COORD_2);
      gluNurbsCurve(nurb, 4, linear_knots, 3, &curve_normals[0][0], 2, GL_MAP1_NORMAL);
    }
    gluEndCurve(nurb);
    return 0;
  }
  gluBeginSurface(nurb);
  if (strcmp(name, "map_spans_color") == 0) {
    static GLfloat span_knots[10] = {0, 0, 0, 0, 1.0f / 3, 2.0f / 3, 1, 1, 1, 1};
    GLfloat net[6][6][3];
    int u, v;
    for (u = 0; u < 6; ++u)
      for (v = 0; v < 6; ++v) {
        net[u][v][0] = 1.2f * ((GLfloat)u - 2.5f);
        net[u][v][1] = 1.2f * ((GLfloat)v - 2.5f);
        net[u][v][2] = (GLfloat)(1.5 * sin(1.3 * u) * cos(1.1 * v));
      }
    gluNurbsSurface(nurb, 10, span_knots, 10, span_knots, 6 * 3, 3, &net[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  } else {
    gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 3, 3, &hill[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  }
  if (strcmp(name, "map_texture") == 0 || strcmp(name, "map_texture_trimmed") == 0) {
    bilinear(nurb, &texture[0][0], 2, GL_MAP2_TEXTURE_COORD_2);
  } else if (strcmp(name, "map_texture_twice") == 0) {
    bilinear(nurb, &texture[0][0], 2, GL_MAP2_TEXTURE_COORD_2);
    bilinear(nurb, &other_texture[0][0], 2, GL_MAP2_TEXTURE_COORD_2);
  } else if (strcmp(name, "map_texture_knots") == 0) {
    /* Linear in u over three points, a knot at 0.4: libnurbs splits the surface there. */
    static GLfloat split_knots[5] = {0, 0, 0.4f, 1, 1};
    GLfloat split[3][2][2] = {{{0, 0}, {0, 1}}, {{3, 0}, {3, 1}}, {{1, 0}, {1, 1}}};
    gluNurbsSurface(nurb, 5, split_knots, 4, linear_knots, 2 * 2, 2, &split[0][0][0], 2, 2, GL_MAP2_TEXTURE_COORD_2);
  } else if (strcmp(name, "map_texture_wide") == 0) {
    /* A texture map over u in [0, 2]: evaluated at the vertex map's u over its own span. */
    static GLfloat wide_knots[4] = {0, 0, 2, 2};
    gluNurbsSurface(nurb, 4, wide_knots, 4, linear_knots, 2 * 2, 2, &texture[0][0], 2, 2, GL_MAP2_TEXTURE_COORD_2);
  } else if (strcmp(name, "map_texture_3") == 0) {
    /* Biquadratic, three components. */
    static GLfloat quadratic_knots[6] = {0, 0, 0, 1, 1, 1};
    GLfloat net[3][3][3];
    int u, v;
    texcoord_components = 3;
    for (u = 0; u < 3; ++u)
      for (v = 0; v < 3; ++v) {
        net[u][v][0] = (GLfloat)u;
        net[u][v][1] = (GLfloat)(v * v);
        net[u][v][2] = (GLfloat)(u == 1 && v == 1 ? 4 : 0);
      }
    gluNurbsSurface(nurb, 6, quadratic_knots, 6, quadratic_knots, 3 * 3, 3, &net[0][0][0], 3, 3,
                    GL_MAP2_TEXTURE_COORD_3);
  } else if (strcmp(name, "map_rational_texture") == 0) {
    texcoord_components = 4;
    bilinear(nurb, &projective[0][0], 4, GL_MAP2_TEXTURE_COORD_4);
  } else if (strcmp(name, "map_color") == 0 || strcmp(name, "map_spans_color") == 0) {
    bilinear(nurb, &colors[0][0], 4, GL_MAP2_COLOR_4);
  } else if (strcmp(name, "map_index") == 0) {
    color_components = 1;
    bilinear(nurb, indices, 1, GL_MAP2_INDEX);
  } else if (strcmp(name, "map_normal") == 0) {
    bilinear(nurb, &normals[0][0], 3, GL_MAP2_NORMAL);
  } else if (strcmp(name, "map_unknown_type") == 0) {
    bilinear(nurb, &texture[0][0], 2, GL_MAP2_TEXTURE_COORD_2);
    bilinear(nurb, &colors[0][0], 4, GL_LINES);
  } else if (strcmp(name, "map_all_data") == 0) {
    bilinear(nurb, &normals[0][0], 3, GL_MAP2_NORMAL);
    bilinear(nurb, &colors[0][0], 4, GL_MAP2_COLOR_4);
    bilinear(nurb, &texture[0][0], 2, GL_MAP2_TEXTURE_COORD_2);
  } else {
    fprintf(stderr, "nurbs_driver: unknown case %s\n", name);
    return 2;
  }
  if (strcmp(name, "map_texture_trimmed") == 0) {
    GLfloat rectangle[5][2] = {{0.2f, 0.3f}, {0.7f, 0.3f}, {0.7f, 0.8f}, {0.2f, 0.8f}, {0.2f, 0.3f}};
    pwl(nurb, &rectangle[0][0], 5);
  } else if (strcmp(name, "map_color") == 0) {
    outer_boundary(nurb);
  }
  gluEndSurface(nurb);
  return 0;
}

int main(int argc, char** argv) {
  const char* name = argc > 1 ? argv[1] : "";
  GLUnurbs* nurb = gluNewNurbsRenderer();
  make_hill();
  gluNurbsProperty(nurb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
  gluNurbsProperty(nurb, GLU_AUTO_LOAD_MATRIX, GL_FALSE);
  load_trim_view(nurb);
  gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 25.0f);
  gluNurbsCallback(nurb, GLU_NURBS_ERROR, (_GLUfuncptr)on_error);
  if (strstr(name, "_data") != NULL) {
    gluNurbsCallbackData(nurb, user_data);
    gluNurbsCallback(nurb, GLU_NURBS_BEGIN_DATA, (_GLUfuncptr)on_begin_data);
    gluNurbsCallback(nurb, GLU_NURBS_VERTEX_DATA, (_GLUfuncptr)on_vertex_data);
    gluNurbsCallback(nurb, GLU_NURBS_NORMAL_DATA, (_GLUfuncptr)on_normal_data);
    gluNurbsCallback(nurb, GLU_NURBS_TEXTURE_COORD_DATA, (_GLUfuncptr)on_texcoord_data);
    gluNurbsCallback(nurb, GLU_NURBS_COLOR_DATA, (_GLUfuncptr)on_color_data);
    gluNurbsCallback(nurb, GLU_NURBS_END_DATA, (_GLUfuncptr)on_end_data);
  } else {
    gluNurbsCallback(nurb, GLU_NURBS_BEGIN, (_GLUfuncptr)on_begin);
    gluNurbsCallback(nurb, GLU_NURBS_VERTEX, (_GLUfuncptr)on_vertex);
    gluNurbsCallback(nurb, GLU_NURBS_NORMAL, (_GLUfuncptr)on_normal);
    gluNurbsCallback(nurb, GLU_NURBS_END, (_GLUfuncptr)on_end);
    if (strncmp(name, "map_", 4) == 0) {
      gluNurbsCallback(nurb, GLU_NURBS_TEXTURE_COORD, (_GLUfuncptr)on_texcoord);
      gluNurbsCallback(nurb, GLU_NURBS_COLOR, (_GLUfuncptr)on_color);
    }
  }

  if (strcmp(name, "outer_domain_distance") == 0 || strcmp(name, "untrimmed_domain_distance") == 0) {
    gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE);
    gluNurbsProperty(nurb, GLU_U_STEP, 20);
    gluNurbsProperty(nurb, GLU_V_STEP, 30);
  } else if (strcmp(name, "outer_parametric_error") == 0 || strcmp(name, "untrimmed_parametric_error") == 0 ||
             strcmp(name, "spans_parametric_error") == 0) {
    gluNurbsProperty(nurb, GLU_SAMPLING_METHOD, GLU_PARAMETRIC_ERROR);
    gluNurbsProperty(nurb, GLU_PARAMETRIC_TOLERANCE, 0.5f);
  }

  if (argc > 2 && strcmp(argv[2], "outline") == 0) gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_OUTLINE_PATCH);
  if (argc > 2 && strcmp(argv[2], "outline_polygon") == 0)
    gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_OUTLINE_POLYGON);

  if (strncmp(name, "map_", 4) == 0) {
    const int status = map_case(nurb, name);
    gluDeleteNurbsRenderer(nurb);
    return status;
  }

  gluBeginSurface(nurb);
  if (strncmp(name, "spans", 5) == 0) {
    /* A bicubic net with knots at thirds (6 x 6 points: three Bézier spans each way); spans_u and
     * spans_v keep one span the other way, spans_uneven has two uneven spans in u and six in v. */
    static GLfloat span_knots[10] = {0, 0, 0, 0, 1.0f / 3, 2.0f / 3, 1, 1, 1, 1};
    static GLfloat bezier_knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    static GLfloat uneven_u_knots[9] = {0, 0, 0, 0, 0.25f, 1, 1, 1, 1};
    static GLfloat uneven_v_knots[13] = {0, 0, 0, 0, 0.1f, 0.3f, 0.4f, 0.6f, 0.8f, 1, 1, 1, 1};
    const GLfloat *u_knots = span_knots, *v_knots = span_knots;
    GLint u_count = 6, v_count = 6;
    GLfloat net[6][9][3];
    int u, v;
    if (strcmp(name, "spans_u") == 0) {
      v_knots = bezier_knots;
      v_count = 4;
    } else if (strcmp(name, "spans_v") == 0) {
      u_knots = bezier_knots;
      u_count = 4;
    } else if (strcmp(name, "spans_uneven") == 0) {
      u_knots = uneven_u_knots;
      v_knots = uneven_v_knots;
      u_count = 5;
      v_count = 9;
    }
    for (u = 0; u < u_count; ++u)
      for (v = 0; v < v_count; ++v) {
        net[u][v][0] = 1.2f * ((GLfloat)u - 0.5f * (GLfloat)(u_count - 1));
        net[u][v][1] = 1.2f * ((GLfloat)v - 0.5f * (GLfloat)(v_count - 1));
        net[u][v][2] = (GLfloat)(1.5 * sin(1.3 * u) * cos(1.1 * v));
      }
    gluNurbsSurface(nurb, u_count + 4, (GLfloat*)u_knots, v_count + 4, (GLfloat*)v_knots, 9 * 3, 3, &net[0][0][0],
                    4, 4, GL_MAP2_VERTEX_3);
  } else if (strncmp(name, "bilinear", 8) == 0) {
    /* A bilinear patch (order 2 both ways), its corners at different heights. */
    static GLfloat linear_knots[4] = {0, 0, 1, 1};
    GLfloat corners[2][2][3] = {{{-3, -3, -1}, {-3, 3, 1}}, {{3, -3, 2}, {3, 3, -2}}};
    gluNurbsSurface(nurb, 4, linear_knots, 4, linear_knots, 2 * 3, 3, &corners[0][0][0], 2, 2, GL_MAP2_VERTEX_3);
  } else if (strcmp(name, "rational_outer") == 0) {
    /* The hill with its four raised points weighted 2 (homogeneous: w x, w y, w z, w). */
    GLfloat weighted[4][4][4];
    int u, v, k;
    for (u = 0; u < 4; ++u)
      for (v = 0; v < 4; ++v) {
        const GLfloat w = (u == 1 || u == 2) && (v == 1 || v == 2) ? 2.0f : 1.0f;
        for (k = 0; k < 3; ++k) weighted[u][v][k] = w * hill[u][v][k];
        weighted[u][v][3] = w;
      }
    gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 4, 4, &weighted[0][0][0], 4, 4, GL_MAP2_VERTEX_4);
  } else {
    gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 3, 3, &hill[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
  }
  if (strcmp(name, "outer") == 0 || strcmp(name, "rational_outer") == 0) {
    outer_boundary(nurb);
  } else if (strcmp(name, "outer_domain_distance") == 0 || strcmp(name, "outer_parametric_error") == 0) {
    outer_boundary(nurb);
  } else if (strcmp(name, "inner_rectangle") == 0) {
    GLfloat rectangle[5][2] = {{0.2f, 0.3f}, {0.7f, 0.3f}, {0.7f, 0.8f}, {0.2f, 0.8f}, {0.2f, 0.3f}};
    pwl(nurb, &rectangle[0][0], 5);
  } else if (strcmp(name, "hole") == 0) {
    GLfloat hole[5][2] = {{0.3f, 0.3f}, {0.3f, 0.6f}, {0.6f, 0.6f}, {0.6f, 0.3f}, {0.3f, 0.3f}};
    outer_boundary(nurb);
    pwl(nurb, &hole[0][0], 5);
  } else if (strcmp(name, "triangle_hole") == 0) {
    GLfloat triangle[4][2] = {{0.3f, 0.3f}, {0.5f, 0.7f}, {0.7f, 0.35f}, {0.3f, 0.3f}};
    outer_boundary(nurb);
    pwl(nurb, &triangle[0][0], 4);
  } else if (strcmp(name, "curve_hole") == 0) {
    GLfloat curve[4][2] = {{0.25f, 0.5f}, {0.25f, 0.75f}, {0.75f, 0.75f}, {0.75f, 0.5f}};
    GLfloat back[2][2] = {{0.75f, 0.5f}, {0.25f, 0.5f}};
    outer_boundary(nurb);
    gluBeginTrim(nurb);
    gluNurbsCurve(nurb, 8, knots, 2, &curve[0][0], 4, GLU_MAP1_TRIM_2);
    gluPwlCurve(nurb, 2, &back[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nurb);
  } else if (strcmp(name, "rational_curve_hole") == 0) {
    /* curve_hole's arch as a rational curve (GLU_MAP1_TRIM_3: u w, v w, w), its inner points weighted 2. */
    GLfloat curve[4][3] = {{0.25f, 0.5f, 1.0f}, {0.5f, 1.5f, 2.0f}, {1.5f, 1.5f, 2.0f}, {0.75f, 0.5f, 1.0f}};
    GLfloat back[2][2] = {{0.75f, 0.5f}, {0.25f, 0.5f}};
    outer_boundary(nurb);
    gluBeginTrim(nurb);
    gluNurbsCurve(nurb, 8, knots, 3, &curve[0][0], 4, GLU_MAP1_TRIM_3);
    gluPwlCurve(nurb, 2, &back[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nurb);
  } else if (strcmp(name, "thin_slab_triangles") == 0) {
    /* Two triangles whose cuts (at their lowest and highest corners) u = 0.5 and 0.505 leave a slab
       thinner than a grid step, its sides broken at the corners: a grid of two lines along u. */
    GLfloat first[4][2] = {{0.3f, 0.3f}, {0.5f, 0.45f}, {0.4f, 0.2f}, {0.3f, 0.3f}};
    GLfloat second[4][2] = {{0.6f, 0.65f}, {0.505f, 0.55f}, {0.7f, 0.8f}, {0.6f, 0.65f}};
    outer_boundary(nurb);
    pwl(nurb, &first[0][0], 4);
    pwl(nurb, &second[0][0], 4);
  } else if (strcmp(name, "trim") == 0) {
    GLfloat curve[4][2] = {{0.25f, 0.5f}, {0.25f, 0.75f}, {0.75f, 0.75f}, {0.75f, 0.5f}};
    GLfloat back[3][2] = {{0.75f, 0.5f}, {0.5f, 0.25f}, {0.25f, 0.5f}};
    outer_boundary(nurb);
    gluBeginTrim(nurb);
    gluNurbsCurve(nurb, 8, knots, 2, &curve[0][0], 4, GLU_MAP1_TRIM_2);
    gluPwlCurve(nurb, 3, &back[0][0], 2, GLU_MAP1_TRIM_2);
    gluEndTrim(nurb);
  } else if (strcmp(name, "two_squares") == 0) {
    /* The nurbs_holes example's loops: a smaller outer rectangle, square holes in different grid rows. */
    GLfloat outer[5][2] = {{0.05f, 0.1f}, {0.95f, 0.1f}, {0.95f, 0.9f}, {0.05f, 0.9f}, {0.05f, 0.1f}};
    GLfloat first[5][2] = {{0.2f, 0.25f}, {0.2f, 0.45f}, {0.4f, 0.45f}, {0.4f, 0.25f}, {0.2f, 0.25f}};
    GLfloat second[5][2] = {{0.55f, 0.5f}, {0.55f, 0.8f}, {0.85f, 0.8f}, {0.85f, 0.5f}, {0.55f, 0.5f}};
    pwl(nurb, &outer[0][0], 5);
    pwl(nurb, &first[0][0], 5);
    pwl(nurb, &second[0][0], 5);
  } else if (strcmp(name, "one_row") == 0) {
    /* Two square holes side by side, in the same grid rows. */
    GLfloat first[5][2] = {{0.2f, 0.4f}, {0.2f, 0.6f}, {0.4f, 0.6f}, {0.4f, 0.4f}, {0.2f, 0.4f}};
    GLfloat second[5][2] = {{0.6f, 0.4f}, {0.6f, 0.6f}, {0.8f, 0.6f}, {0.8f, 0.4f}, {0.6f, 0.4f}};
    outer_boundary(nurb);
    pwl(nurb, &first[0][0], 5);
    pwl(nurb, &second[0][0], 5);
  } else if (strcmp(name, "shared_cut") == 0) {
    /* Two holes with a side each on u = 0.4, in different rows: one cut runs along both. */
    GLfloat first[5][2] = {{0.2f, 0.2f}, {0.2f, 0.5f}, {0.4f, 0.5f}, {0.4f, 0.2f}, {0.2f, 0.2f}};
    GLfloat second[5][2] = {{0.4f, 0.6f}, {0.4f, 0.8f}, {0.7f, 0.8f}, {0.7f, 0.6f}, {0.4f, 0.6f}};
    outer_boundary(nurb);
    pwl(nurb, &first[0][0], 5);
    pwl(nurb, &second[0][0], 5);
  } else if (strcmp(name, "cut_through") == 0) {
    /* Holes overlapping in u: the cuts through each one's sides cross the other's top and bottom. */
    GLfloat first[5][2] = {{0.2f, 0.2f}, {0.2f, 0.4f}, {0.5f, 0.4f}, {0.5f, 0.2f}, {0.2f, 0.2f}};
    GLfloat second[5][2] = {{0.3f, 0.6f}, {0.3f, 0.8f}, {0.7f, 0.8f}, {0.7f, 0.6f}, {0.3f, 0.6f}};
    outer_boundary(nurb);
    pwl(nurb, &first[0][0], 5);
    pwl(nurb, &second[0][0], 5);
  } else if (strcmp(name, "thin_row") == 0 || strcmp(name, "bilinear_thin_row") == 0) {
    /* Holes stacked 0.01 apart: the piece between them is thinner than a v step. */
    GLfloat first[5][2] = {{0.2f, 0.2f}, {0.2f, 0.5f}, {0.6f, 0.5f}, {0.6f, 0.2f}, {0.2f, 0.2f}};
    GLfloat second[5][2] = {{0.2f, 0.51f}, {0.2f, 0.8f}, {0.6f, 0.8f}, {0.6f, 0.51f}, {0.2f, 0.51f}};
    outer_boundary(nurb);
    pwl(nurb, &first[0][0], 5);
    pwl(nurb, &second[0][0], 5);
  } else if (strcmp(name, "thin_slab") == 0 || strcmp(name, "bilinear_thin_slab") == 0) {
    /* Holes whose cuts at u = 0.4 and 0.41 make a slab thinner than a u step, both spanning it. */
    GLfloat first[5][2] = {{0.4f, 0.3f}, {0.4f, 0.5f}, {0.6f, 0.5f}, {0.6f, 0.3f}, {0.4f, 0.3f}};
    GLfloat second[5][2] = {{0.2f, 0.6f}, {0.2f, 0.8f}, {0.41f, 0.8f}, {0.41f, 0.6f}, {0.2f, 0.6f}};
    outer_boundary(nurb);
    pwl(nurb, &first[0][0], 5);
    pwl(nurb, &second[0][0], 5);
  } else if (strcmp(name, "grid_touching") == 0) {
    /* A triangle whose top edge lies on the grid line v = 34/68 and whose apex is on u = 27/54. */
    GLfloat triangle[4][2] = {{0.3f, 0.5f}, {0.7f, 0.5f}, {0.5f, 0.2f}, {0.3f, 0.5f}};
    outer_boundary(nurb);
    pwl(nurb, &triangle[0][0], 4);
  } else if (strcmp(name, "hole_shapes") == 0) {
    /* The nurbs_hole_shapes example's loops: trim.c's smaller rectangle with a square and a triangle. */
    GLfloat outer[5][2] = {{0.05f, 0.1f}, {0.95f, 0.1f}, {0.95f, 0.9f}, {0.05f, 0.9f}, {0.05f, 0.1f}};
    GLfloat square[5][2] = {{0.2f, 0.25f}, {0.2f, 0.45f}, {0.4f, 0.45f}, {0.4f, 0.25f}, {0.2f, 0.25f}};
    GLfloat triangle[4][2] = {{0.55f, 0.5f}, {0.7f, 0.8f}, {0.85f, 0.55f}, {0.55f, 0.5f}};
    pwl(nurb, &outer[0][0], 5);
    pwl(nurb, &square[0][0], 5);
    pwl(nurb, &triangle[0][0], 4);
  } else if (strcmp(name, "wide_pieces") == 0) {
    /* A band of the domain with a triangle in it: pieces wider than tall, whose grids have more
     * columns than rows. */
    GLfloat outer[5][2] = {{0.05f, 0.4f}, {0.95f, 0.4f}, {0.95f, 0.6f}, {0.05f, 0.6f}, {0.05f, 0.4f}};
    GLfloat triangle[4][2] = {{0.3f, 0.45f}, {0.5f, 0.55f}, {0.7f, 0.47f}, {0.3f, 0.45f}};
    pwl(nurb, &outer[0][0], 5);
    pwl(nurb, &triangle[0][0], 4);
  } else if (strcmp(name, "spans_outer") == 0) {
    outer_boundary(nurb);
  } else if (strcmp(name, "spans_inner") == 0) {
    /* A rectangle across knot lines both ways, its sides off them. */
    GLfloat rectangle[5][2] = {{0.2f, 0.1f}, {0.8f, 0.1f}, {0.8f, 0.9f}, {0.2f, 0.9f}, {0.2f, 0.1f}};
    pwl(nurb, &rectangle[0][0], 5);
  } else if (strcmp(name, "untrimmed") != 0 && strcmp(name, "untrimmed_parametric_error") != 0 &&
             strcmp(name, "untrimmed_domain_distance") != 0 && strcmp(name, "spans") != 0 &&
             strcmp(name, "spans_parametric_error") != 0 && strcmp(name, "spans_u") != 0 &&
             strcmp(name, "spans_v") != 0 && strcmp(name, "spans_uneven") != 0) {
    fprintf(stderr, "nurbs_driver: unknown case %s\n", name);
    return 2;
  }
  gluEndSurface(nurb);
  gluDeleteNurbsRenderer(nurb);
  return 0;
}
