/* A window opened without GLUT_DEPTH, drawing with GL_DEPTH_TEST enabled
 * (a common mistake): with no depth buffer GL skips the depth test, so the
 * later of two overlapping objects covers the earlier whatever their
 * depths. The far quad, drawn last, covers the near one, and the sphere
 * shows its back faces through its front. glGetIntegerv(GL_DEPTH_BITS) is 0. */
#include <GL/glut.h>
#include <stdio.h>

static void display(void) {
  GLint bits = -1;
  const GLfloat light[4] = {1.0f, 1.0f, 1.0f, 0.0f};
  const GLfloat green[4] = {0.3f, 0.8f, 0.3f, 1.0f};
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glColor3f(0.9f, 0.2f, 0.2f);
  glRectf(-2.0f, -1.0f, 0.5f, 1.0f); /* near */
  glPushMatrix();
  glTranslatef(0.0f, 0.0f, -3.0f);
  glColor3f(0.2f, 0.3f, 0.9f);
  glRectf(-0.5f, -1.5f, 2.5f, 0.5f); /* far, drawn last */
  glPopMatrix();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, green);
  glTranslatef(-0.3f, 1.2f, 0.5f);
  glutSolidSphere(0.8, 16, 12);
  glDisable(GL_LIGHTING);
  glGetIntegerv(GL_DEPTH_BITS, &bits);
  if (bits != 0) fprintf(stderr, "GL_DEPTH_BITS is %d\n", (int)bits);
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
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(280, 220);
  glutCreateWindow("No depth buffer");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
