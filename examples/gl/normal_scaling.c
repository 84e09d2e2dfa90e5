/* GL_NORMALIZE and GL_RESCALE_NORMAL under a scaling modelview: lit spheres
 * drawn through glScalef, so their eye-space normals (the
 * inverse transpose of the modelview's 3x3 times the unit normals) are not
 * unit length. Columns: scale 0.5 (normals twice as long: brighter, a
 * tighter highlight), scale 2 (darker), non-uniform (0.5, 1.5, 1). Rows:
 * GL_NORMALIZE off, GL_RESCALE_NORMAL (unit again for uniform scales, not
 * for the non-uniform one), GL_NORMALIZE on; the last row flat shaded and
 * two-sided with the sphere cut open, normalize off, then a quad whose
 * glNormal is 3 units long under the identity. */
#include <GL/glut.h>

static void sphere(GLUquadric* quadric, float x, float y, const float scale[3]) {
  glPushMatrix();
  glTranslatef(x, y, -10.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glScalef(scale[0], scale[1], scale[2]);
  gluSphere(quadric, 0.7 / scale[1], 20, 14); /* 0.7 tall on screen */
  glPopMatrix();
}

static void row(GLUquadric* quadric, float y) {
  static const float scales[3][3] = {{0.5f, 0.5f, 0.5f}, {2.0f, 2.0f, 2.0f}, {0.5f, 1.5f, 1.0f}};
  int i;
  for (i = 0; i < 3; i++) sphere(quadric, -2.6f + 2.6f * (float)i, y, scales[i]);
}

static void display(void) {
  static const float half[3] = {0.5f, 0.5f, 0.5f}, stretched[3] = {0.5f, 1.5f, 1.0f};
  GLfloat position[] = {1.0f, 1.5f, 2.0f, 0.0f};
  GLfloat diffuse[] = {0.6f, 0.5f, 0.4f, 1.0f};
  GLfloat back_diffuse[] = {0.2f, 0.6f, 0.3f, 1.0f};
  GLfloat specular[] = {0.5f, 0.5f, 0.45f, 1.0f};
  GLdouble cut[4] = {0.0, 1.0, 0.3, 0.2};
  GLUquadric* quadric = gluNewQuadric();
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
  glMaterialfv(GL_BACK, GL_DIFFUSE, back_diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);

  row(quadric, 3.3f);
  glEnable(GL_RESCALE_NORMAL);
  row(quadric, 1.1f);
  glDisable(GL_RESCALE_NORMAL);
  glEnable(GL_NORMALIZE);
  row(quadric, -1.1f);
  glDisable(GL_NORMALIZE);

  glShadeModel(GL_FLAT);
  sphere(quadric, -2.6f, -3.3f, half);
  glShadeModel(GL_SMOOTH);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glPushMatrix();
  glTranslatef(0.0f, -3.3f, -10.0f);
  glClipPlane(GL_CLIP_PLANE0, cut);
  glEnable(GL_CLIP_PLANE0);
  glPopMatrix();
  sphere(quadric, 0.0f, -3.3f, stretched);
  glDisable(GL_CLIP_PLANE0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);

  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 3.0f);
  glVertex3f(1.8f, -4.0f, -10.0f);
  glVertex3f(3.4f, -4.0f, -10.0f);
  glNormal3f(0.0f, 0.0f, 0.5f);
  glVertex3f(3.4f, -2.6f, -10.0f);
  glVertex3f(1.8f, -2.6f, -10.0f);
  glEnd();
  gluDeleteQuadric(quadric);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(300, 320);
  glutCreateWindow("Normal scaling");
  glEnable(GL_DEPTH_TEST);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
