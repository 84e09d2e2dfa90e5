/* Red-cyan anaglyph stereo with glColorMask: the left eye's view of a lit
 * teapot goes to the red channel only, the depth buffer is cleared (the mask
 * leaves the colours), and the right eye's view goes to green and blue. A
 * masked glClear then tints a band of the window blue without touching its
 * red and green, and a bar drawn with glDepthMask off is not hidden by what
 * follows it. */
#include <GL/freeglut.h>

static void teapot_from(float eye_x) {
  GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f};
  GLfloat white[] = {0.9f, 0.9f, 0.9f, 1.0f};
  glLoadIdentity();
  gluLookAt(eye_x, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);
  glEnable(GL_LIGHTING);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glutSolidTeapot(1.2);
  glDisable(GL_LIGHTING);
}

static void display(void) {
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
  teapot_from(-0.3f);
  glClear(GL_DEPTH_BUFFER_BIT);
  glPushAttrib(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
  teapot_from(0.3f);
  glPopAttrib();

  /* A clear of the blue channel only, in a band across the bottom. */
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 280, 40);
  glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_FALSE);
  glClearColor(0.0f, 0.0f, 0.8f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);

  /* A yellow bar with depth writes off, then a green one behind it that
   * still shows where they cross; finally lines with green writes masked. */
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glDepthMask(GL_FALSE);
  glColor3f(1.0f, 1.0f, 0.0f);
  glRectf(-2.5f, 1.2f, 0.5f, 1.6f);
  glDepthMask(GL_TRUE);
  glColor3f(0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS);
  glVertex3f(-0.5f, 1.0f, -1.0f);
  glVertex3f(2.5f, 1.0f, -1.0f);
  glVertex3f(2.5f, 1.8f, -1.0f);
  glVertex3f(-0.5f, 1.8f, -1.0f);
  glEnd();
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_LINES);
  glVertex3f(-2.8f, -1.2f, 0.5f);
  glVertex3f(2.8f, -0.6f, 0.5f);
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (double)w / (double)h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(280, 220);
  glutCreateWindow("Colour mask");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
