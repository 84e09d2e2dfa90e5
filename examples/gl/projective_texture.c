/* Projective texturing: s, t and r divided by q at each fragment, as GL
 * specifies, interpolated perspective-correct. Left: a quad under an
 * orthographic view whose glTexCoord4f q differs at each corner (s and t
 * premultiplied by q, so the checker bends across the quad); middle: a
 * trapezoid with (s q, t q, 0, q) coordinates, the classic way to keep a
 * texture undistorted on it; right: a spotlight-style projection, the
 * texture matrix a bias, a perspective and a look-at, applied to
 * eye-linear generated coordinates (s, t, r, q) of a floor and a wall. */
#include <GL/glut.h>

#define SIZE 16
static GLubyte checker[SIZE][SIZE][3];

static void make_texture(void) {
  int i, j;
  GLuint name;
  for (i = 0; i < SIZE; i++) {
    for (j = 0; j < SIZE; j++) {
      const int dark = ((i & 2) == 0) ^ ((j & 2) == 0);
      checker[i][j][0] = (GLubyte)(dark ? 30 : 240);
      checker[i][j][1] = (GLubyte)(dark ? 50 : 120 + 8 * i);
      checker[i][j][2] = (GLubyte)(dark ? 110 : 60 + 10 * j);
    }
  }
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, SIZE, SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

static void projected(void) {
  static const GLfloat s_plane[] = {1, 0, 0, 0}, t_plane[] = {0, 1, 0, 0}, r_plane[] = {0, 0, 1, 0},
                       q_plane[] = {0, 0, 0, 1};
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.0, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 2.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  /* The eye planes under the camera's modelview: the coordinates are world positions. */
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGenfv(GL_S, GL_EYE_PLANE, s_plane);
  glTexGenfv(GL_T, GL_EYE_PLANE, t_plane);
  glTexGenfv(GL_R, GL_EYE_PLANE, r_plane);
  glTexGenfv(GL_Q, GL_EYE_PLANE, q_plane);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_GEN_R);
  glEnable(GL_TEXTURE_GEN_Q);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0.0f);
  glScalef(0.5f, 0.5f, 1.0f);
  gluPerspective(30.0, 1.0, 1.0, 20.0);
  gluLookAt(2.0, 4.0, 3.0, 0.2, 0.0, -0.3, 0.0, 1.0, 0.0);
  glMatrixMode(GL_MODELVIEW);
  glBegin(GL_QUADS);
  glVertex3f(-2.1f, 0.0f, 2.2f);
  glVertex3f(2.3f, 0.0f, 2.1f);
  glVertex3f(2.2f, 0.0f, -2.3f);
  glVertex3f(-2.2f, 0.0f, -2.1f);
  glVertex3f(-2.2f, 0.0f, -2.1f);
  glVertex3f(2.2f, 0.0f, -2.3f);
  glVertex3f(2.1f, 2.6f, -2.2f);
  glVertex3f(-2.3f, 2.5f, -2.0f);
  glEnd();
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_GEN_R);
  glDisable(GL_TEXTURE_GEN_Q);
}

static void display(void) {
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);

  glViewport(0, 0, 120, 120);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUADS);
  glTexCoord4f(0.0f, 0.0f, 0.0f, 1.0f);
  glVertex2f(0.05f, 0.05f);
  glTexCoord4f(3.0f, 0.0f, 0.0f, 3.0f);
  glVertex2f(0.95f, 0.07f);
  glTexCoord4f(0.5f, 0.5f, 0.0f, 0.5f);
  glVertex2f(0.93f, 0.95f);
  glTexCoord4f(0.0f, 2.0f, 0.0f, 2.0f);
  glVertex2f(0.06f, 0.92f);
  glEnd();

  glViewport(120, 0, 120, 120);
  glBegin(GL_QUADS);
  glTexCoord4f(0.0f, 0.0f, 0.0f, 2.0f);
  glVertex2f(0.03f, 0.06f);
  glTexCoord4f(2.0f, 0.0f, 0.0f, 2.0f);
  glVertex2f(0.97f, 0.06f);
  glTexCoord4f(0.5f, 0.5f, 0.0f, 0.5f);
  glVertex2f(0.62f, 0.94f);
  glTexCoord4f(0.0f, 0.5f, 0.0f, 0.5f);
  glVertex2f(0.38f, 0.94f);
  glEnd();

  glViewport(240, 0, 120, 120);
  glEnable(GL_DEPTH_TEST);
  projected();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_TEXTURE_2D);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(360, 120);
  glutCreateWindow("Projective texture");
  make_texture();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
