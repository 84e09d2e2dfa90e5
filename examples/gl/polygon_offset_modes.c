/* glPolygonOffset for polygons drawn as lines and points (GL_POLYGON_OFFSET_LINE,
 * GL_POLYGON_OFFSET_POINT): a filled sphere with its own facets drawn over it
 * in GL_LINE mode, pulled forward so that every edge on the visible side
 * wins the depth test; a filled torus with its vertices in GL_POINT mode,
 * pulled forward too; and a square whose outline, drawn in its plane in
 * GL_LINE mode, is pushed back behind it and disappears, while GL_POINT mode
 * ignores the line offset (its corner points are offset by nothing). */
#include <GL/freeglut.h>

static void display(void) {
  glClearColor(0.95f, 0.95f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glLoadIdentity();
  glTranslatef(-1.2f, 0.5f, -6.0f);
  glRotatef(65.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.8f, 0.8f, 0.75f);
  glutSolidSphere(1.0, 16, 10);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(-1.0f, -1.0f);
  glColor3f(0.1f, 0.1f, 0.5f);
  glutSolidSphere(1.0, 16, 10);
  glDisable(GL_POLYGON_OFFSET_LINE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  glLoadIdentity();
  glTranslatef(1.3f, 0.6f, -6.0f);
  glRotatef(55.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.7f, 0.75f, 0.8f);
  glutSolidTorus(0.3, 0.8, 8, 18);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glEnable(GL_POLYGON_OFFSET_POINT);
  glPolygonOffset(-1.0f, -4.0f);
  glPointSize(3.0f);
  glColor3f(0.6f, 0.1f, 0.1f);
  glutSolidTorus(0.3, 0.8, 8, 18);
  glDisable(GL_POLYGON_OFFSET_POINT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  glLoadIdentity();
  glTranslatef(0.0f, -1.3f, -6.0f);
  glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.5f, 0.6f, 0.5f);
  glRectf(-0.8f, -0.6f, 0.8f, 0.6f);
  glPushAttrib(GL_POLYGON_BIT);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(2.0f, 8.0f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glColor3f(0.9f, 0.1f, 0.9f);
  glRectf(-0.8f, -0.6f, 0.8f, 0.6f);
  glTranslatef(0.0f, 0.0f, 0.3f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glPointSize(5.0f);
  glRectf(-0.5f, -0.3f, 0.5f, 0.3f);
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
  glutInitWindowSize(300, 230);
  glutCreateWindow("Polygon offset of lines and points");
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
