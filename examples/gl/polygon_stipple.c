/* Polygon stipple in the manner of the Programming Guide's polys.c: a
 * filled rectangle, then the same shape with a motif pattern and with a
 * halftone (the patterns are aligned to the window, not to the shape), a
 * stippled smooth-shaded triangle, and a stipple set in a display list and
 * restored by glPushAttrib(GL_POLYGON_STIPPLE_BIT). */
#include <GL/glut.h>

static GLubyte motif[128], halftone[128], stripes[128];
static GLuint list;

static void rectangle(float x, float y) { glRectf(x, y, x + 80.0f, y + 80.0f); }

static void display(void) {
  GLubyte read_back[128];
  int i, same = 1;
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  rectangle(15.0f, 15.0f);
  glEnable(GL_POLYGON_STIPPLE);
  glPolygonStipple(motif);
  glColor3f(1.0f, 0.7f, 0.2f);
  rectangle(110.0f, 15.0f);
  glPolygonStipple(halftone);
  glColor3f(0.3f, 0.8f, 1.0f);
  rectangle(205.5f, 17.0f);

  glPushAttrib(GL_POLYGON_STIPPLE_BIT);
  glCallList(list);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(300.0f, 15.0f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(390.0f, 15.0f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(345.0f, 95.0f);
  glEnd();
  glPopAttrib();
  /* The halftone is back, and glGetPolygonStipple returns it. */
  glGetPolygonStipple(read_back);
  for (i = 0; i < 128; ++i) same = same && read_back[i] == halftone[i];
  glColor3f(same ? 0.0f : 1.0f, same ? 1.0f : 0.0f, 0.0f);
  glRectf(300.0f, 100.0f, 390.0f, 110.0f);
  glDisable(GL_POLYGON_STIPPLE);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  int row, byte;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(400, 120);
  glutCreateWindow("Polygon stipple");
  for (row = 0; row < 32; ++row) {
    for (byte = 0; byte < 4; ++byte) {
      /* A diamond motif, asymmetric so that a flipped or mirrored pattern shows. */
      int d = (row < 16 ? row : 31 - row) / 2;
      motif[row * 4 + byte] = (GLubyte)((0xF0u >> (d % 4)) | (byte == 0 && row < 4 ? 0x0F : 0));
      halftone[row * 4 + byte] = (GLubyte)(row % 2 ? 0x55 : 0xAA);
      stripes[row * 4 + byte] = (GLubyte)(row % 8 < 3 ? 0xFF : byte == 1 ? 0x81 : 0x00);
    }
  }
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPolygonStipple(stripes);
  glEndList();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
