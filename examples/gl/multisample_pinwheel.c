/* Multisampling (GLUT_MULTISAMPLE): the drawable's sample counts, written to
 * $GLINT_OUTPUT/multisample.txt; a pinwheel of thin rotated triangles,
 * flat and smooth-shaded, over a checkerboard, drawn with GL_MULTISAMPLE on
 * (left) and off (right, aliased into every sample); two triangles crossing
 * in depth, whose edge of intersection is resolved per sample; a blended
 * translucent quad over an edge; and a rectangle at pixel centres. */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#ifndef GL_MULTISAMPLE
#define GL_MULTISAMPLE 0x809D
#endif
#ifndef GL_SAMPLE_BUFFERS
#define GL_SAMPLE_BUFFERS 0x80A8
#define GL_SAMPLES 0x80A9
#endif

static void write_state(void) {
  char path[1024];
  const char* dir = getenv("GLINT_OUTPUT");
  GLint buffers = -1, samples = -1;
  GLboolean on, off;
  FILE* out;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &buffers);
  glGetIntegerv(GL_SAMPLES, &samples);
  on = glIsEnabled(GL_MULTISAMPLE);
  glDisable(GL_MULTISAMPLE);
  off = glIsEnabled(GL_MULTISAMPLE);
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_MULTISAMPLE);
  glPopAttrib();
  snprintf(path, sizeof path, "%s/multisample.txt", dir != NULL ? dir : ".");
  out = fopen(path, "w");
  if (out == NULL) return;
  fprintf(out, "sample_buffers %d samples %d glut_samples %d enabled %d disabled %d popped %d\n", buffers, samples,
          glutGet(GLUT_WINDOW_NUM_SAMPLES), on, off, glIsEnabled(GL_MULTISAMPLE));
  fclose(out);
}

static void pinwheel(void) {
  int i;
  for (i = 0; i < 17; ++i) {
    glPushMatrix();
    glRotatef(360.0f * (float)i / 17.0f, 0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex2f(0.12f, 0.0f);
    if (i % 2 == 1) glColor3f(1.0f, 0.2f, 0.4f);
    glVertex2f(0.9f, 0.0f);
    glVertex2f(0.85f, 0.13f);
    glEnd();
    glPopMatrix();
  }
}

static void scene(void) {
  int i, j;
  glColor3f(0.4f, 0.3f, 0.1f);
  glBegin(GL_QUADS);
  for (i = 0; i < 8; ++i)
    for (j = 0; j < 8; ++j)
      if ((i + j) % 2 == 0) {
        glVertex2f(-1.0f + 0.25f * (float)i, -1.0f + 0.25f * (float)j);
        glVertex2f(-0.75f + 0.25f * (float)i, -1.0f + 0.25f * (float)j);
        glVertex2f(-0.75f + 0.25f * (float)i, -0.75f + 0.25f * (float)j);
        glVertex2f(-1.0f + 0.25f * (float)i, -0.75f + 0.25f * (float)j);
      }
  glEnd();
  pinwheel();
}

static void display(void) {
  glClearColor(0.0f, 0.0f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(-2.0, 2.0, -1.5, 1.5);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  glEnable(GL_MULTISAMPLE);
  glPushMatrix();
  glTranslatef(-1.0f, 0.3f, 0.0f);
  scene();
  glPopMatrix();
  glDisable(GL_MULTISAMPLE);
  glPushMatrix();
  glTranslatef(1.0f, 0.3f, 0.0f);
  scene();
  glPopMatrix();

  /* Two triangles through each other: the depth test per sample. */
  glEnable(GL_MULTISAMPLE);
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.8f, 0.0f);
  glVertex3f(-1.9f, -1.4f, -0.5f);
  glVertex3f(-0.6f, -1.3f, 0.5f);
  glVertex3f(-1.3f, -0.75f, 0.5f);
  glColor3f(0.2f, 0.4f, 1.0f);
  glVertex3f(-1.9f, -1.1f, 0.6f);
  glVertex3f(-0.7f, -1.45f, -0.6f);
  glVertex3f(-0.9f, -0.8f, -0.2f);
  glEnd();
  glDisable(GL_DEPTH_TEST);

  /* Translucent, blended per sample over the edges below it. */
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(1.0f, 1.0f, 1.0f, 0.5f);
  glPushMatrix();
  glTranslatef(0.2f, -1.1f, 0.0f);
  glRotatef(17.0f, 0.0f, 0.0f, 1.0f);
  glRectf(-0.3f, -0.2f, 0.3f, 0.2f);
  glPopMatrix();
  glDisable(GL_BLEND);

  /* Edges through pixel centres and between them (the window is 400 x 300). */
  glColor3f(0.0f, 1.0f, 0.0f);
  glRectf(0.8f, -1.4f, 1.2f, -0.8f);
  glColor3f(1.0f, 0.0f, 1.0f);
  glRectf(1.405f, -1.4f, 1.9f, -0.805f);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_MULTISAMPLE);
  glutInitWindowSize(400, 300);
  glutCreateWindow("multisample_pinwheel");
  write_state();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
