/* The stencil buffer (GLUT_STENCIL, glStencilFunc, glStencilOp): on the
 * left a lit teapot reflected in a floor, the reflection drawn only where
 * the floor wrote 1 into the stencil buffer (GL_REPLACE, colour writes off)
 * and the floor blended over it. On the right, overlapping triangles count
 * their overlaps with GL_INCR (and one takes them back with GL_DECR and one
 * inverts with GL_INVERT under a write mask of 0x0f); full-window quads then
 * paint each count in its colour with GL_EQUAL, and a last quad the counts
 * above 3 (GL_LESS than the count). glGetIntegerv(GL_STENCIL_BITS) must be 8. */
#include <GL/glut.h>
#include <stdio.h>

static void floor_quad(void) {
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glVertex3f(-2.0f, 0.0f, 2.0f);
  glVertex3f(2.0f, 0.0f, 2.0f);
  glVertex3f(2.0f, 0.0f, -2.0f);
  glVertex3f(-2.0f, 0.0f, -2.0f);
  glEnd();
}

static void teapot(void) {
  const GLfloat gold[4] = {0.9f, 0.7f, 0.2f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, gold);
  glPushMatrix();
  glTranslatef(0.0f, 0.8f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glutSolidTeapot(0.7);
  glPopMatrix();
}

static void reflection(void) {
  const GLfloat light[4] = {0.5f, 1.0f, 1.0f, 0.0f};
  glViewport(0, 0, 200, 200);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 2.5, 5.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glLightfv(GL_LIGHT0, GL_POSITION, light);

  /* The floor into the stencil buffer only. */
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDepthMask(GL_FALSE);
  floor_quad();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);

  /* The reflection where the floor is. */
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glEnable(GL_LIGHTING);
  glPushMatrix();
  glScalef(1.0f, -1.0f, 1.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glFrontFace(GL_CW);
  teapot();
  glFrontFace(GL_CCW);
  glPopMatrix();
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glDisable(GL_STENCIL_TEST);

  /* The floor over it, half transparent, then the teapot itself. */
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(0.3f, 0.4f, 0.8f, 0.6f);
  floor_quad();
  glDisable(GL_BLEND);
  glEnable(GL_LIGHTING);
  teapot();
  glDisable(GL_LIGHTING);
}

static void triangle(float x, float y, float size) {
  glBegin(GL_TRIANGLES);
  glVertex2f(x, y);
  glVertex2f(x + size, y + 0.2f * size);
  glVertex2f(x + 0.4f * size, y + size);
  glEnd();
}

static void counting(void) {
  static const GLfloat colors[5][3] = {
      {0.1f, 0.1f, 0.1f}, {0.8f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.2f}, {0.2f, 0.2f, 0.9f}, {0.9f, 0.9f, 0.2f}};
  int i;
  glViewport(200, 0, 200, 200);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 1.0, 0.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  for (i = 0; i < 5; ++i) triangle(0.05f + 0.1f * (float)i, 0.1f + 0.08f * (float)i, 0.5f);
  glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
  triangle(0.3f, 0.05f, 0.3f);
  glStencilMask(0x0f);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  triangle(0.65f, 0.6f, 0.3f);
  glStencilMask(0xff);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  for (i = 0; i < 4; ++i) {
    glStencilFunc(GL_EQUAL, i, 0xff);
    glColor3fv(colors[i]);
    glRectf(0.0f, 0.0f, 1.0f, 1.0f);
  }
  /* Counts above 3 (the masked GL_INVERT's 15 among them). */
  glStencilFunc(GL_LESS, 3, 0xff);
  glColor3fv(colors[4]);
  glRectf(0.0f, 0.0f, 1.0f, 1.0f);
  glDisable(GL_STENCIL_TEST);
  glEnable(GL_DEPTH_TEST);
}

static void display(void) {
  GLint bits = 0;
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  reflection();
  counting();
  glGetIntegerv(GL_STENCIL_BITS, &bits);
  if (bits != 8) fprintf(stderr, "GL_STENCIL_BITS is %d\n", (int)bits);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
  glutInitWindowSize(400, 200);
  glutCreateWindow("Stencil reflection");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
