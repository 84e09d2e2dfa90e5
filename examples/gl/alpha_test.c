/* The alpha test (glAlphaFunc, GL_ALPHA_TEST): a leaf cut out of a quad by
 * its texture's alpha (GL_GREATER 0.5, nearest filtering), a smooth triangle
 * whose vertex alphas run from 0 to 1 cut at GL_LESS 0.6, and the pixels a
 * failing fragment leaves: it writes no depth, so the quad behind shows
 * through the leaf's holes. Points pass GL_GEQUAL 0.25 with alpha 0.3; the
 * lines, alpha 0.2, do not. */
#include <GL/glut.h>
#include <math.h>

#define SIZE 64
static GLubyte leaf[SIZE][SIZE][4];
static GLuint name;

static void make_texture(void) {
  int i, j;
  for (i = 0; i < SIZE; i++) {
    for (j = 0; j < SIZE; j++) {
      /* An ellipse with a notch: alpha 1 inside, falling off outside. */
      const float x = (j - SIZE / 2 + 0.5f) / (SIZE / 2), y = (i - SIZE / 2 + 0.5f) / (SIZE / 2);
      float inside = 1.0f - (x * x / 0.8f + y * y / 0.35f);
      if (x > 0.4f && fabsf(y) < 0.12f) inside = -1.0f;
      leaf[i][j][0] = (GLubyte)(60 + 3 * i);
      leaf[i][j][1] = (GLubyte)(200 - j);
      leaf[i][j][2] = 40;
      leaf[i][j][3] = (GLubyte)(inside > 0.0f ? 255 : (inside > -0.5f ? (int)(255 * (1.0f + 2.0f * inside)) : 0));
    }
  }
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, leaf);
}

static void display(void) {
  int i;
  glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);

  glEnable(GL_ALPHA_TEST);
  /* The leaf, in front, drawn first: its holes must not hide the quad behind. */
  glAlphaFunc(GL_GREATER, 0.5f);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f); glVertex3f(-2.4f, -0.6f, 0.5f);
  glTexCoord2f(1.0f, 0.0f); glVertex3f(0.2f, -0.9f, 0.5f);
  glTexCoord2f(1.0f, 1.0f); glVertex3f(0.4f, 1.3f, 0.5f);
  glTexCoord2f(0.0f, 1.0f); glVertex3f(-2.2f, 1.5f, 0.5f);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_ALPHA_TEST);
  glColor4f(0.8f, 0.3f, 0.3f, 1.0f);
  glRectf(-2.0f, -0.3f, -0.2f, 0.9f);  /* behind the leaf */

  /* A triangle with a smooth alpha, cut where alpha reaches 0.6. */
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_LESS, 0.6f);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_TRIANGLES);
  glColor4f(1.0f, 1.0f, 0.2f, 0.0f); glVertex3f(0.6f, -1.6f, 0.0f);
  glColor4f(0.2f, 0.6f, 1.0f, 1.0f); glVertex3f(2.6f, -1.2f, 0.0f);
  glColor4f(1.0f, 0.4f, 0.8f, 0.5f); glVertex3f(1.6f, 1.6f, 0.0f);
  glEnd();

  /* Points that pass, lines that do not. */
  glAlphaFunc(GL_GEQUAL, 0.25f);
  glPointSize(4.0f);
  glColor4f(1.0f, 1.0f, 1.0f, 0.3f);
  glBegin(GL_POINTS);
  for (i = 0; i < 10; ++i) glVertex3f(-2.5f + 0.5f * (float)i, -1.9f, 0.0f);
  glEnd();
  glColor4f(1.0f, 1.0f, 1.0f, 0.2f);
  glBegin(GL_LINES);
  glVertex3f(-2.5f, 1.9f, 0.0f);
  glVertex3f(2.5f, 1.9f, 0.0f);
  glEnd();
  glDisable(GL_ALPHA_TEST);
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
  glutCreateWindow("Alpha test");
  glEnable(GL_DEPTH_TEST);
  make_texture();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
