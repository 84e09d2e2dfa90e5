/* Render to texture the GL 1.1 way: a lit, smooth-shaded scene is drawn,
 * copied from the framebuffer with glCopyTexImage2D (RGB) and
 * glCopyTexImage1D (a luminance row), part of it replaced with
 * glCopyTexSubImage2D, then the window is cleared and the copies are drawn
 * as textures on a turned quad and a band. */
#include <GL/glut.h>

static GLuint names[2];

static void draw_scene(void) {
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.2f, 0.2f);
  glVertex2f(-0.9f, -0.8f);
  glColor3f(0.2f, 1.0f, 0.3f);
  glVertex2f(0.9f, -0.6f);
  glColor3f(0.3f, 0.4f, 1.0f);
  glVertex2f(0.0f, 0.9f);
  glEnd();
  glColor3f(1.0f, 1.0f, 0.0f);
  glRectf(-0.3f, -0.3f, 0.3f, 0.3f);
}

static void display(void) {
  /* The scene in the lower-left 64 x 64 pixels, copied to texture 0. */
  glViewport(0, 0, 64, 64);
  glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  draw_scene();
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 64, 64, 0);
  /* A second, smaller drawing replaces a 32 x 32 corner of it. */
  glViewport(0, 0, 32, 32);
  glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  draw_scene();
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 32, 32, 0, 0, 32, 32);
  /* One row across the first drawing's middle as a 1D luminance texture. */
  glBindTexture(GL_TEXTURE_1D, names[1]);
  glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_LUMINANCE, 0, 16, 32, 0);

  glViewport(0, 0, 256, 160);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.6, 1.6, -1.0, 1.0, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1.0f, 1.0f, 1.0f);
  glEnable(GL_TEXTURE_2D);
  glPushMatrix();
  glTranslatef(-0.6f, 0.0f, 0.0f);
  glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f); glVertex2f(-0.8f, -0.8f);
  glTexCoord2f(1.0f, 0.0f); glVertex2f(0.8f, -0.8f);
  glTexCoord2f(1.0f, 1.0f); glVertex2f(0.8f, 0.8f);
  glTexCoord2f(0.0f, 1.0f); glVertex2f(-0.8f, 0.8f);
  glEnd();
  glPopMatrix();
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_TEXTURE_1D);
  glColor3f(1.0f, 0.8f, 0.6f);
  glBegin(GL_QUADS);
  glTexCoord1f(0.0f); glVertex2f(0.5f, -0.9f);
  glTexCoord1f(0.0f); glVertex2f(1.5f, -0.9f);
  glTexCoord1f(1.0f); glVertex2f(1.5f, 0.9f);
  glTexCoord1f(1.0f); glVertex2f(0.5f, 0.9f);
  glEnd();
  glDisable(GL_TEXTURE_1D);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(256, 160);
  glutCreateWindow("Copy tex image");
  glGenTextures(2, names);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_1D, names[1]);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
