/* User clip planes, as the OpenGL Programming Guide's clip.c uses them: a
 * wire sphere with its lower and left halves clipped away (planes given
 * under the modelview of the time, kept in eye space), a lit solid torus cut
 * by a slanted plane (its colours interpolated along the cut), and points
 * and lines clipped too; glPushAttrib(GL_TRANSFORM_BIT) restores the planes. */
#include <GL/glut.h>

static void display(void) {
  GLdouble lower[4] = {0.0, 1.0, 0.0, 0.0};
  GLdouble left[4] = {1.0, 0.0, 0.0, 0.0};
  GLdouble slanted[4] = {1.0, 1.0, 0.5, 0.2};
  GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f};
  GLfloat gold[] = {0.9f, 0.7f, 0.2f, 1.0f};
  int i;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glColor3f(1.0f, 1.0f, 1.0f);
  glPushMatrix();
  glTranslatef(-1.4f, 0.0f, -5.0f);
  glClipPlane(GL_CLIP_PLANE0, lower);
  glEnable(GL_CLIP_PLANE0);
  glClipPlane(GL_CLIP_PLANE1, left);
  glEnable(GL_CLIP_PLANE1);
  glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
  glutWireSphere(1.0, 20, 16);
  glPopMatrix();

  /* The same planes, saved and changed inside a push, restored after it. */
  glPushAttrib(GL_TRANSFORM_BIT);
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_CLIP_PLANE1);
  glPushMatrix();
  glTranslatef(1.3f, 0.0f, -5.0f);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glClipPlane(GL_CLIP_PLANE3, slanted);
  glEnable(GL_CLIP_PLANE3);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, gold);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
  glutSolidTorus(0.3, 0.8, 16, 32);
  glDisable(GL_LIGHTING);
  glPopMatrix();
  glPopAttrib();

  /* Back to planes 0 and 1 (from the sphere's modelview): a smooth-shaded
   * triangle, a fan of lines and a row of points cut by them. */
  glPushMatrix();
  glTranslatef(-1.4f, 0.0f, -5.0f);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex3f(-1.0f, -1.6f, 0.5f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex3f(1.5f, -1.2f, 0.5f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex3f(0.5f, 1.6f, 0.5f);
  glEnd();
  glColor3f(0.3f, 1.0f, 1.0f);
  glBegin(GL_LINES);
  for (i = 0; i < 8; ++i) {
    glVertex3f(-1.8f, -1.8f + 0.45f * (float)i, 0.8f);
    glVertex3f(1.8f, 1.8f - 0.45f * (float)i, 0.8f);
  }
  glEnd();
  glPointSize(3.0f);
  glBegin(GL_POINTS);
  for (i = 0; i < 12; ++i) glVertex3f(-1.6f + 0.3f * (float)i, 0.2f, 0.9f);
  glEnd();
  glPopMatrix();
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_CLIP_PLANE1);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(360, 240);
  glutCreateWindow("Clip planes");
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
