/* Winding rules in the manner of the OpenGL Programming Guide's tesswind.c:
 * four sets of contours (three nested squares wound the same way, the same
 * with the middle one reversed, two overlapping squares, and a
 * self-intersecting star), each tessellated under the five winding rules,
 * one column per rule (odd, nonzero, positive, negative, |n| >= 2), filled,
 * and in a last row the boundary of the nested squares alone
 * (GLU_TESS_BOUNDARY_ONLY) drawn as line loops. */
#include <GL/freeglut.h>

#include <stdlib.h>

static GLuint first_list;
static const GLenum rules[5] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                                GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};

static void GLAPIENTRY begin_cb(GLenum which) { glBegin(which); }
static void GLAPIENTRY end_cb(void) { glEnd(); }
static void GLAPIENTRY vertex_cb(void* data) { glVertex3dv((const GLdouble*)data); }

static GLdouble* combined[256];
static int combined_count;
static void GLAPIENTRY combine_cb(GLdouble coords[3], void* data[4], GLfloat weight[4], void** out) {
  GLdouble* v = (GLdouble*)malloc(3 * sizeof *v);
  (void)data;
  (void)weight;
  v[0] = coords[0];
  v[1] = coords[1];
  v[2] = coords[2];
  combined[combined_count++] = v;
  *out = v;
}

/* The contours of each set, in a 0..50 square. */
static GLdouble nested[3][4][3] = {{{5, 5, 0}, {45, 5, 0}, {45, 45, 0}, {5, 45, 0}},
                                   {{12, 12, 0}, {38, 12, 0}, {38, 38, 0}, {12, 38, 0}},
                                   {{19, 19, 0}, {31, 19, 0}, {31, 31, 0}, {19, 31, 0}}};
static GLdouble reversed[3][4][3] = {{{5, 5, 0}, {45, 5, 0}, {45, 45, 0}, {5, 45, 0}},
                                     {{12, 12, 0}, {12, 38, 0}, {38, 38, 0}, {38, 12, 0}},
                                     {{19, 19, 0}, {31, 19, 0}, {31, 31, 0}, {19, 31, 0}}};
static GLdouble overlapping[2][4][3] = {{{5, 5, 0}, {32, 5, 0}, {32, 32, 0}, {5, 32, 0}},
                                        {{18, 18, 0}, {45, 18, 0}, {45, 45, 0}, {18, 45, 0}}};
static GLdouble star[5][3] = {{25, 46, 0}, {37, 8, 0}, {5, 32, 0}, {45, 32, 0}, {13, 8, 0}};

static void tessellate(GLUtesselator* tess, int contours, int count, GLdouble (*points)[3]) {
  int c, i;
  gluTessBeginPolygon(tess, NULL);
  for (c = 0; c < contours; ++c) {
    gluTessBeginContour(tess);
    for (i = 0; i < count; ++i) gluTessVertex(tess, points[c * count + i], points[c * count + i]);
    gluTessEndContour(tess);
  }
  gluTessEndPolygon(tess);
}

static void init(void) {
  GLUtesselator* tess = gluNewTess();
  int r;
  gluTessCallback(tess, GLU_TESS_VERTEX, (_GLUfuncptr)vertex_cb);
  gluTessCallback(tess, GLU_TESS_BEGIN, (_GLUfuncptr)begin_cb);
  gluTessCallback(tess, GLU_TESS_END, (_GLUfuncptr)end_cb);
  gluTessCallback(tess, GLU_TESS_COMBINE, (_GLUfuncptr)combine_cb);
  first_list = glGenLists(25);
  for (r = 0; r < 5; ++r) {
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, rules[r]);
    gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);
    glNewList(first_list + 5 * r + 0, GL_COMPILE);
    tessellate(tess, 3, 4, &nested[0][0]);
    glEndList();
    glNewList(first_list + 5 * r + 1, GL_COMPILE);
    tessellate(tess, 3, 4, &reversed[0][0]);
    glEndList();
    glNewList(first_list + 5 * r + 2, GL_COMPILE);
    tessellate(tess, 2, 4, &overlapping[0][0]);
    glEndList();
    glNewList(first_list + 5 * r + 3, GL_COMPILE);
    tessellate(tess, 1, 5, star);
    glEndList();
    gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
    glNewList(first_list + 5 * r + 4, GL_COMPILE);
    tessellate(tess, 3, 4, &reversed[0][0]);
    glEndList();
  }
  gluDeleteTess(tess);
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
}

static void display(void) {
  static const GLfloat colors[5][3] = {
      {1.0f, 0.8f, 0.3f}, {0.4f, 0.9f, 0.5f}, {0.4f, 0.7f, 1.0f}, {1.0f, 0.5f, 0.8f}, {1.0f, 1.0f, 1.0f}};
  int r, set;
  glClear(GL_COLOR_BUFFER_BIT);
  for (r = 0; r < 5; ++r) {
    for (set = 0; set < 5; ++set) {
      glPushMatrix();
      glTranslatef(5.0f + 55.0f * (float)r, 5.0f + 55.0f * (float)(4 - set), 0.0f);
      glColor3fv(colors[set]);
      glCallList(first_list + 5 * r + set);
      glPopMatrix();
    }
  }
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 285.0, 0.0, 285.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void cleanup(void) {
  int i;
  for (i = 0; i < combined_count; ++i) free(combined[i]);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(285, 285);
  glutCreateWindow("Winding rules");
  init();
  atexit(cleanup);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
