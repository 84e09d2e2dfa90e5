/* The scissor test: a clear of one box, a lit teapot and lines drawn through
 * another, text cut by it, and glPushAttrib(GL_SCISSOR_BIT) restoring the box. */
#include <GL/freeglut.h>

static void display(void) {
  GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f};
  GLfloat copper[] = {0.85f, 0.5f, 0.3f, 1.0f};
  int i;
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.1f, 0.12f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  /* A lighter panel: only the box is cleared. */
  glEnable(GL_SCISSOR_TEST);
  glScissor(30, 20, 200, 150);
  glClearColor(0.25f, 0.3f, 0.35f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  /* The teapot and a fan of lines, cut by a narrower box (then the old box back). */
  glPushAttrib(GL_SCISSOR_BIT);
  glScissor(60, 10, 130, 190);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, copper);
  glEnable(GL_LIGHTING);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
  glutSolidTeapot(1.3);
  glDisable(GL_LIGHTING);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glColor3f(0.9f, 0.9f, 0.5f);
  glBegin(GL_LINES);
  for (i = 0; i < 12; ++i) {
    glVertex3f(-3.0f, -1.8f + 0.3f * (float)i, 1.0f);
    glVertex3f(3.0f, 1.8f - 0.3f * (float)i, 1.0f);
  }
  glEnd();
  glPopAttrib();

  /* Text across the panel's edge: the glyphs outside it are not drawn. */
  glDisable(GL_DEPTH_TEST);
  glColor3f(1.0f, 1.0f, 1.0f);
  glRasterPos3f(-2.9f, -1.55f, 0.0f);
  glutBitmapString(GLUT_BITMAP_8_BY_13, (const unsigned char*)"scissor box 30,20 200x150");
  glEnable(GL_DEPTH_TEST);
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
  glutCreateWindow("Scissor test");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
