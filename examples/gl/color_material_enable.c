/* glEnable(GL_COLOR_MATERIAL) as the Programming Guide's colormat.c uses it:
 * a grey diffuse material set with glMaterial, then colour material enabled
 * without a glColor. Mesa lights the sphere with the material's grey until
 * the next glColor reaches the material, which glint reproduces; a colour
 * set before the enable does not count, one after it does, and a colour
 * array is tracked vertex by vertex at once. */
#include <GL/glut.h>

static void lit_sphere(float x, float y) {
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glutSolidSphere(0.4, 24, 16);
  glPopMatrix();
}

static void display(void) {
  static const GLfloat grey[] = {0.5f, 0.5f, 0.5f, 1.0f};
  static const GLfloat blue[] = {0.2f, 0.3f, 0.9f, 1.0f};
  static const GLfloat quad[] = {-0.4f, -0.4f, 0.4f, -0.4f, 0.4f, 0.4f, -0.4f, 0.4f};
  static const GLfloat normals[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  static const GLfloat colors[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  /* Enabled without a glColor: the material's grey. */
  glColor3f(1.0f, 0.2f, 0.2f); /* before the enable: does not reach the material */
  glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  lit_sphere(-1.0f, 0.5f);

  /* The next glColor reaches it. */
  glColor3f(0.9f, 0.8f, 0.1f);
  lit_sphere(0.0f, 0.5f);

  /* Disabled, given blue, enabled again: blue, not the current yellow. */
  glDisable(GL_COLOR_MATERIAL);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
  glEnable(GL_COLOR_MATERIAL);
  lit_sphere(1.0f, 0.5f);

  /* A colour array is tracked at once, vertex by vertex. */
  glDisable(GL_COLOR_MATERIAL);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
  glEnable(GL_COLOR_MATERIAL);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, quad);
  glNormalPointer(GL_FLOAT, 0, normals);
  glColorPointer(3, GL_FLOAT, 0, colors);
  glPushMatrix();
  glTranslatef(-0.5f, -0.6f, 0.0f);
  glDrawArrays(GL_QUADS, 0, 4);
  glPopMatrix();
  glDisableClientState(GL_COLOR_ARRAY);
  /* Then an immediate-mode quad after the array: the last array colour
   * did not become the current colour, so the material is still grey. */
  glPushMatrix();
  glTranslatef(0.5f, -0.6f, 0.0f);
  glDrawArrays(GL_QUADS, 0, 4);
  glPopMatrix();
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_COLOR_MATERIAL);
  glFlush();
}

int main(int argc, char** argv) {
  static const GLfloat position[] = {1.0f, 1.0f, 1.0f, 0.0f};
  static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(240, 160);
  glutCreateWindow("color_material_enable");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1.5, 1.5, -1.0, 1.0, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
