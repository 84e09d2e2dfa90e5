/* The GLU tessellator in the manner of the OpenGL Programming Guide's tess.c:
 * a rectangle with a triangular hole, a concave arrow, and a self-intersecting
 * five-pointed star whose crossings the combine callback makes into new
 * vertices, mixing the colours of the four vertices around each with the
 * tessellator's weights. Each is compiled into a display list from the
 * callbacks' glBegin / glVertex / glEnd. */
#include <GL/freeglut.h>

#include <stdlib.h>

typedef struct {
  GLdouble xyz[3];
  GLfloat rgb[3];
} ColoredVertex;

static GLuint hole_list, arrow_list, star_list;

static void GLAPIENTRY begin_cb(GLenum which) { glBegin(which); }
static void GLAPIENTRY end_cb(void) { glEnd(); }
static void GLAPIENTRY vertex_cb(void* data) { glVertex3dv((const GLdouble*)data); }
static void GLAPIENTRY colored_vertex_cb(void* data) {
  const ColoredVertex* v = (const ColoredVertex*)data;
  glColor3fv(v->rgb);
  glVertex3dv(v->xyz);
}

/* New vertices at the crossings, their colour the weighted mix of the four
 * around them; freed after the list is compiled. */
static ColoredVertex* combined[64];
static int combined_count;
static void GLAPIENTRY combine_cb(GLdouble coords[3], void* data[4], GLfloat weight[4], void** out) {
  ColoredVertex* v = (ColoredVertex*)malloc(sizeof *v);
  int i, k;
  for (i = 0; i < 3; ++i) v->xyz[i] = coords[i];
  for (k = 0; k < 3; ++k) {
    v->rgb[k] = 0;
    for (i = 0; i < 4; ++i)
      if (data[i] != NULL) v->rgb[k] += weight[i] * ((ColoredVertex*)data[i])->rgb[k];
  }
  combined[combined_count++] = v;
  *out = v;
}

static void init(void) {
  GLdouble rect[4][3] = {{50, 50, 0}, {200, 50, 0}, {200, 200, 0}, {50, 200, 0}};
  GLdouble tri[3][3] = {{75, 75, 0}, {125, 175, 0}, {175, 75, 0}};
  GLdouble arrow[7][3] = {{230, 60, 0}, {330, 60, 0}, {330, 30, 0}, {380, 110, 0},
                          {330, 190, 0}, {330, 160, 0}, {230, 160, 0}};
  ColoredVertex star[5] = {{{250, 250, 0}, {1, 0, 1}},
                           {{325, 400, 0}, {1, 1, 0}},
                           {{400, 250, 0}, {0, 1, 1}},
                           {{200, 350, 0}, {1, 0, 0}},
                           {{400, 350, 0}, {0, 1, 0}}};
  GLUtesselator* tess = gluNewTess();
  int i;

  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  gluTessCallback(tess, GLU_TESS_VERTEX, (_GLUfuncptr)vertex_cb);
  gluTessCallback(tess, GLU_TESS_BEGIN, (_GLUfuncptr)begin_cb);
  gluTessCallback(tess, GLU_TESS_END, (_GLUfuncptr)end_cb);

  hole_list = glGenLists(3);
  arrow_list = hole_list + 1;
  star_list = hole_list + 2;
  glNewList(hole_list, GL_COMPILE);
  glShadeModel(GL_FLAT);
  gluTessBeginPolygon(tess, NULL);
  gluTessBeginContour(tess);
  for (i = 0; i < 4; ++i) gluTessVertex(tess, rect[i], rect[i]);
  gluTessEndContour(tess);
  gluTessBeginContour(tess);
  for (i = 0; i < 3; ++i) gluTessVertex(tess, tri[i], tri[i]);
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
  glEndList();

  glNewList(arrow_list, GL_COMPILE);
  gluTessBeginPolygon(tess, NULL);
  gluTessBeginContour(tess);
  for (i = 0; i < 7; ++i) gluTessVertex(tess, arrow[i], arrow[i]);
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
  glEndList();

  gluTessCallback(tess, GLU_TESS_VERTEX, (_GLUfuncptr)colored_vertex_cb);
  gluTessCallback(tess, GLU_TESS_COMBINE, (_GLUfuncptr)combine_cb);
  gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
  glNewList(star_list, GL_COMPILE);
  glShadeModel(GL_SMOOTH);
  gluTessBeginPolygon(tess, NULL);
  gluTessBeginContour(tess);
  for (i = 0; i < 5; ++i) gluTessVertex(tess, star[i].xyz, &star[i]);
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
  glEndList();
  gluDeleteTess(tess);
  for (i = 0; i < combined_count; ++i) free(combined[i]);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  glCallList(hole_list);
  glColor3f(0.3f, 0.6f, 1.0f);
  glCallList(arrow_list);
  glCallList(star_list);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 420.0, 0.0, 420.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(300, 300);
  glutCreateWindow("Tessellated polygons");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
