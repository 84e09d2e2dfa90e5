/* Contour lines generated from the vertices, as the OpenGL Programming
 * Guide's texgen.c draws them: a 1D stripe texture whose s coordinate
 * glTexGen computes. The left teapot has object-linear stripes
 * (GL_OBJECT_PLANE, fixed to the teapot as it turns); the right one
 * eye-linear stripes (GL_EYE_PLANE, fixed in the eye space of the modelview
 * matrix at glTexGen time), with t generated too and a texture matrix
 * that scales s afterwards. */
#include <GL/glut.h>

#define STRIPES 32
static GLubyte stripes[STRIPES][4];
static const GLfloat slanted[] = {1.0f, 1.0f, 1.0f, 0.0f};
static const GLfloat x_equal_zero[] = {1.0f, 0.0f, 0.0f, 0.0f};
static const GLfloat y_plane[] = {0.0f, 1.0f, 0.0f, 0.0f};

static void make_stripes(void) {
  int j;
  for (j = 0; j < STRIPES; j++) {
    stripes[j][0] = (GLubyte)((j <= 4) ? 255 : 0);
    stripes[j][1] = (GLubyte)((j > 4) ? 255 : 0);
    stripes[j][2] = (GLubyte)(j * 6);
    stripes[j][3] = 255;
  }
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, slanted);
  glEnable(GL_TEXTURE_GEN_S);
  glPushMatrix();
  glTranslatef(-1.6f, 0.0f, 0.0f);
  glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glutSolidTeapot(1.0);
  glPopMatrix();

  /* The eye planes are taken under the identity modelview: fixed to the eye. */
  glPushMatrix();
  glLoadIdentity();
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGenfv(GL_S, GL_EYE_PLANE, x_equal_zero);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGenfv(GL_T, GL_EYE_PLANE, y_plane);
  glPopMatrix();
  glEnable(GL_TEXTURE_GEN_T);
  glMatrixMode(GL_TEXTURE);
  glScalef(0.5f, 1.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glTranslatef(1.6f, 0.0f, 0.0f);
  glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(60.0f, 0.0f, 1.0f, 0.0f);
  glutSolidTeapot(1.0);
  glPopMatrix();
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-3.2, 3.2, -3.2 * h / w, 3.2 * h / w, -10.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(256, 160);
  glutCreateWindow("Texgen contours");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  make_stripes();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, STRIPES, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripes);
  glEnable(GL_TEXTURE_1D);
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_NORMALIZE);
  glFrontFace(GL_CW);
  glCullFace(GL_BACK);
  glMaterialf(GL_FRONT, GL_SHININESS, 64.0f);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
