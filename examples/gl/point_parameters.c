/* Point parameters (OpenGL 1.4): glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION)
 * sizes each point by its distance d from the eye, size * sqrt(1 / (a + b d + c d^2)),
 * within GL_POINT_SIZE_MIN and GL_POINT_SIZE_MAX (Mesa takes d as the eye-space
 * |z|). Two rows of points at depths 1, 2, 2 and 4 turned by 30 degrees about
 * the eye, the second row with the sizes clamped to [3, 6]. */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glut.h>

/* Points at distances 1.25, 2, 2.5 and 5 from the eye, depths 1, 2, 2 and 4. */
static void row(void) {
  glBegin(GL_POINTS);
  glColor3f(1.0f, 0.3f, 0.3f);
  glVertex3f(-0.75f, 0.0f, -1.0f);
  glColor3f(0.3f, 1.0f, 0.3f);
  glVertex3f(0.0f, 0.0f, -2.0f);
  glColor3f(0.3f, 0.3f, 1.0f);
  glVertex3f(1.5f, 0.0f, -2.0f);
  glColor3f(1.0f, 1.0f, 0.3f);
  glVertex3f(3.0f, 0.0f, -4.0f);
  glEnd();
}

static void display(void) {
  static const GLfloat attenuation[3] = {0.0f, 0.0f, 1.0f};
  glClear(GL_COLOR_BUFFER_BIT);
  glPointSize(10.0f);
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attenuation);
  glLoadIdentity();
  glRotatef(-30.0f, 1.0f, 0.0f, 0.0f); /* a turn about the eye keeps the distances: a lower row */
  row();
  glLoadIdentity();
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glPointParameterf(GL_POINT_SIZE_MIN, 3.0f);
  glPointParameterf(GL_POINT_SIZE_MAX, 6.0f);
  row();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -1.0, 1.0, 0.5, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(160, 160);
  glutCreateWindow("point parameters");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
