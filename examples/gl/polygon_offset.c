/* Hidden-line drawing with glPolygonOffset: a sphere and a torus filled in
 * the background colour with GL_POLYGON_OFFSET_FILL pushed back, then their
 * wireframes, whose lines are no longer lost in the filled surfaces' depth;
 * and a decal: a square drawn after, and coplanar with, a larger one, pulled
 * forward by a negative offset so that it wins the depth test. */
#include <GL/freeglut.h>

static void display(void) {
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glLoadIdentity();
  glTranslatef(-1.1f, 0.3f, -6.0f);
  glRotatef(70.0f, 1.0f, 0.0f, 0.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  glColor3f(1.0f, 1.0f, 1.0f);
  glutSolidSphere(1.0, 18, 12);
  glutSolidTorus(0.2, 1.5, 10, 28);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glColor3f(0.1f, 0.1f, 0.4f);
  glutWireSphere(1.0, 18, 12);
  glutWireTorus(0.2, 1.5, 10, 28);

  /* The decal: a big grey square, then a red one in its plane, offset forward. */
  glLoadIdentity();
  glTranslatef(1.6f, -0.4f, -6.0f);
  glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.6f, 0.6f, 0.6f);
  glRectf(-0.9f, -0.9f, 0.9f, 0.9f);
  glPushAttrib(GL_POLYGON_BIT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -2.0f);
  glColor3f(0.9f, 0.2f, 0.2f);
  glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
  glPopAttrib();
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
  glutCreateWindow("Polygon offset");
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
