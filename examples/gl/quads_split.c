/* Smooth-shaded quads, whose colours show the diagonal they are split
 * along: glBegin(GL_QUADS), glDrawArrays and glDrawElements (Mesa splits
 * the last along the other diagonal), a GL_QUAD_STRIP both ways, and flat
 * shaded quads (the fourth vertex's colour). */
#include <GL/glut.h>

static const GLfloat corners[] = {0, 0, 60, 0, 60, 60, 0, 60, 0, 0, 60, 0, 0, 30, 60, 30, 0, 60, 60, 60};
static const GLfloat colors[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1};
static const GLubyte quad_indices[] = {0, 1, 2, 3};
static const GLushort strip_indices[] = {4, 5, 6, 7, 8, 9};

static void at(float x, float y) {
  glLoadIdentity();
  glTranslatef(x, y, 0.0f);
}

static void display(void) {
  int i;
  glClear(GL_COLOR_BUFFER_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, corners);
  glColorPointer(3, GL_FLOAT, 0, colors);
  glShadeModel(GL_SMOOTH);
  at(5.0f, 75.0f);
  glBegin(GL_QUADS);
  for (i = 0; i < 4; ++i) glArrayElement(i);
  glEnd();
  at(75.0f, 75.0f);
  glDrawArrays(GL_QUADS, 0, 4);
  at(145.0f, 75.0f);
  glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, quad_indices);
  at(215.0f, 75.0f);
  glDrawArrays(GL_QUAD_STRIP, 4, 6);
  at(5.0f, 5.0f);
  glDrawElements(GL_QUAD_STRIP, 6, GL_UNSIGNED_SHORT, strip_indices);
  glShadeModel(GL_FLAT);
  at(75.0f, 5.0f);
  glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, quad_indices);
  at(145.0f, 5.0f);
  glDrawArrays(GL_QUAD_STRIP, 4, 6);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glShadeModel(GL_SMOOTH);
  at(215.0f, 5.0f);
  glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, quad_indices);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(280, 140);
  glutCreateWindow("Quads and their diagonals");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
