/* Stippled lines in the manner of the Programming Guide's lines.c: dotted,
 * dashed and dash-dot patterns, a strip (one pattern run across its
 * segments) beside separate segments (the pattern restarts at each), a
 * repeat factor, a loop, and a stipple compiled into a display list and
 * saved by glPushAttrib(GL_LINE_BIT). */
#include <GL/glut.h>

static GLuint list;

static void segment(float x0, float y0, float x1, float y1) {
  glBegin(GL_LINES);
  glVertex2f(x0, y0);
  glVertex2f(x1, y1);
  glEnd();
}

static void display(void) {
  int i;
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 1.0f, 1.0f);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0x0101);
  segment(20.0f, 140.0f, 120.0f, 140.0f);
  glLineStipple(1, 0x00FF);
  segment(120.0f, 140.0f, 220.0f, 140.0f);
  glLineStipple(1, 0x1C47);
  segment(220.0f, 140.0f, 320.0f, 140.0f);

  /* One strip: the pattern runs on across its vertices. */
  glColor3f(1.0f, 0.8f, 0.2f);
  glBegin(GL_LINE_STRIP);
  for (i = 0; i < 7; ++i) glVertex2f(20.0f + 50.0f * (float)i, 115.0f);
  glEnd();
  /* Separate segments: the pattern starts again at each. */
  for (i = 0; i < 6; ++i) segment(20.0f + 50.0f * (float)i, 95.0f, 70.0f + 50.0f * (float)i, 95.0f);

  /* A repeat factor, slanted and steep lines, and a loop. */
  glColor3f(0.4f, 0.9f, 1.0f);
  glLineStipple(5, 0x1C47);
  segment(20.0f, 75.0f, 320.0f, 75.0f);
  glLineStipple(2, 0x3333);
  segment(20.0f, 10.0f, 160.0f, 60.0f);
  segment(180.0f, 10.0f, 200.0f, 65.0f);
  glBegin(GL_LINE_LOOP);
  glVertex2f(230.0f, 15.0f);
  glVertex2f(310.0f, 20.0f);
  glVertex2f(290.0f, 60.0f);
  glEnd();

  /* A stipple from a display list, undone by glPopAttrib. */
  glPushAttrib(GL_LINE_BIT);
  glCallList(list);
  glColor3f(1.0f, 0.3f, 0.6f);
  segment(330.0f, 10.0f, 330.0f, 150.0f);
  glPopAttrib();
  glColor3f(0.5f, 1.0f, 0.4f);
  segment(345.0f, 10.0f, 345.0f, 150.0f);
  glDisable(GL_LINE_STIPPLE);
  segment(355.0f, 10.0f, 355.0f, 150.0f);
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
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(360, 160);
  glutCreateWindow("Line stipple");
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glLineStipple(3, 0xF0F0);
  glEndList();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
