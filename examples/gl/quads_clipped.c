/* GL_QUADS as Mesa's llvmpipe splits them: a quad of glBegin/glEnd along
 * its first and third vertices, but along its second and fourth when a
 * vertex of the same draw (the vertices between two flushes) needs
 * clipping; four colours per quad show the diagonal. A glRectf is a quad
 * too. The glPointSize calls end a draw (they flush in both libraries). */
#include <GL/glut.h>
static void quad(float x0, float y0, float x1, float y1) {
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0);
  glVertex2f(x0, y0);
  glColor3f(0, 1, 0);
  glVertex2f(x1, y0);
  glColor3f(0, 0, 1);
  glVertex2f(x1, y1);
  glColor3f(1, 1, 1);
  glVertex2f(x0, y1);
  glEnd();
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0, 100, 0, 100);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  quad(5, 5, 45, 45); /* inside the view */
  glPointSize(2.0f);
  glPointSize(1.0f);
  quad(55, 5, 120, 45); /* across the right edge */
  glPointSize(2.0f);
  glPointSize(1.0f);
  glNormal3f(0, 0, 1);
  glColor3f(1, 1, 1);
  /* Inside, but drawn with a clipped one: both split along 1-3. */
  quad(5, 55, 45, 95);
  quad(90, 55, 130, 95);
  glPointSize(2.0f);
  glPointSize(1.0f);
  glRectf(55, 55, 85, 95);
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(100, 100);
  glutCreateWindow("quads_clipped");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
