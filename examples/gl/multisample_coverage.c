/* Sample coverage (GL 1.3, GLUT_MULTISAMPLE): glSampleCoverage with
 * GL_SAMPLE_COVERAGE, GL_SAMPLE_ALPHA_TO_COVERAGE and GL_SAMPLE_ALPHA_TO_ONE.
 * Mesa 22.3's llvmpipe resolves a window's samples by taking sample 0, so
 * only sample 0's share shows: a coverage value keeps it from 0.25 up (the
 * mask is the value's first floor(4 value) samples), inverted below 0.25;
 * alpha to coverage drops fragments of alpha 0 (sample 0 needs alpha > 0);
 * alpha to one makes blended fragments opaque. Top row: coverage values
 * and inversions on a triangle and a rectangle each, one with
 * GL_MULTISAMPLE off, one from a display list. Middle row: a texture whose alpha runs
 * from 0 up, with alpha to coverage unblended, blended, blended with alpha
 * to one, with the alpha test, with GL_MULTISAMPLE off; a smooth alpha
 * ramp from 0; a fragment of alpha 0 in front of a farther one. Bottom row:
 * glDrawPixels plain, with alpha to coverage and with a coverage of 0.1,
 * and glBitmap with coverages of 0.1 and 0.3. */
#include <GL/glut.h>

#define TEX 8
static GLubyte texels[TEX][TEX][4];
static GLubyte image[16][16][4];
static GLubyte bitmap[16][2];
static GLuint list;

static void make_data(void) {
  int i, j;
  for (i = 0; i < TEX; i++)
    for (j = 0; j < TEX; j++) {
      texels[i][j][0] = (GLubyte)(40 + 25 * j);
      texels[i][j][1] = (GLubyte)(220 - 20 * i);
      texels[i][j][2] = 90;
      /* 0 on the diagonal and in the first column, 1/255 in the second, then rising */
      texels[i][j][3] = (GLubyte)(i == j || j == 0 ? 0 : j == 1 ? 1 : 36 * j + 3 * i);
    }
  for (i = 0; i < 16; i++) {
    for (j = 0; j < 16; j++) {
      image[i][j][0] = (GLubyte)(16 * j);
      image[i][j][1] = 200;
      image[i][j][2] = (GLubyte)(16 * i);
      image[i][j][3] = (GLubyte)(((i / 4) + (j / 4)) % 2 ? 0 : 160);
    }
    bitmap[i][0] = (GLubyte)(0xf0 >> (i % 4));
    bitmap[i][1] = 0xaa;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

static void rect(float x, float y, float w, float h) { glRectf(x, y, x + w, y + h); }

static void covered_shapes(float x, float y) {
  glColor3f(0.95f, 0.8f, 0.2f);
  glBegin(GL_TRIANGLES);
  glVertex2f(x + 1.3f, y + 1.1f);
  glVertex2f(x + 26.7f, y + 4.6f);
  glVertex2f(x + 9.2f, y + 27.4f);
  glEnd();
  glColor3f(0.2f, 0.6f, 0.95f);
  rect(x + 14.0f, y + 14.0f, 12.0f, 12.0f);
}

/* A quarter pixel in, so that no texel edge passes through a pixel centre. */
static void textured(float x, float y) {
  x += 0.25f;
  y += 0.25f;
  glEnable(GL_TEXTURE_2D);
  glColor4f(1, 1, 1, 1);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(x, y);
  glTexCoord2f(1, 0);
  glVertex2f(x + 28, y);
  glTexCoord2f(1, 1);
  glVertex2f(x + 28, y + 28);
  glTexCoord2f(0, 1);
  glVertex2f(x, y + 28);
  glEnd();
  glDisable(GL_TEXTURE_2D);
}

static void backdrop(float x, float y) {
  glColor3f(0.5f, 0.1f, 0.1f);
  rect(x, y, 28, 28);
}

static void display(void) {
  static const float values[] = {0.0f, 0.24f, 0.25f, 0.6f, 1.0f, 0.2f, 0.25f, 1.0f};
  int k;
  glClearColor(0.1f, 0.1f, 0.15f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 320.0, 0.0, 104.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  /* Top row: coverage values, the last three inverted. */
  glEnable(GL_SAMPLE_COVERAGE);
  for (k = 0; k < 8; k++) {
    glSampleCoverage(values[k], k >= 5 ? GL_TRUE : GL_FALSE);
    covered_shapes(2.0f + 32.0f * k, 72.0f);
  }
  glSampleCoverage(0.0f, GL_FALSE);
  glDisable(GL_MULTISAMPLE); /* no mask without multisampling */
  covered_shapes(258.0f, 72.0f);
  glEnable(GL_MULTISAMPLE);
  glCallList(list); /* coverage 0.1, inverted */
  covered_shapes(290.0f, 72.0f);
  glDisable(GL_SAMPLE_COVERAGE);

  /* Middle row: alpha to coverage and alpha to one over a dark red backdrop. */
  for (k = 0; k < 8; k++) backdrop(2.0f + 32.0f * k, 38.0f);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  textured(2.0f, 38.0f);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  textured(34.0f, 38.0f);
  glEnable(GL_SAMPLE_ALPHA_TO_ONE);
  textured(66.0f, 38.0f);
  glDisable(GL_BLEND);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_LESS, 0.5f);
  textured(98.0f, 38.0f);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_MULTISAMPLE);
  textured(130.0f, 38.0f);
  glEnable(GL_MULTISAMPLE);
  glDisable(GL_SAMPLE_ALPHA_TO_ONE);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUADS);
  glColor4f(0.9f, 0.9f, 0.9f, 0.0f);
  glVertex2f(162, 38);
  glColor4f(0.3f, 0.9f, 0.3f, 1.0f);
  glVertex2f(190, 38);
  glVertex2f(190, 66);
  glColor4f(0.9f, 0.9f, 0.9f, 0.0f);
  glVertex2f(162, 66);
  glEnd();
  glEnable(GL_DEPTH_TEST);
  glColor4f(1, 1, 1, 0);
  glRectf(194, 38, 222, 66); /* z 0: alpha 0, so no depth either */
  glColor4f(0.2f, 0.3f, 1, 1);
  glBegin(GL_QUADS);
  glVertex3f(200, 44, -0.5f);
  glVertex3f(254, 44, -0.5f);
  glVertex3f(254, 60, -0.5f);
  glVertex3f(200, 60, -0.5f);
  glEnd();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);

  /* Bottom row: pixel rectangles. */
  for (k = 0; k < 5; k++) backdrop(2.0f + 32.0f * k, 4.0f);
  glRasterPos2f(8, 10);
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glRasterPos2f(40, 10);
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glEnable(GL_SAMPLE_COVERAGE);
  glSampleCoverage(0.1f, GL_FALSE);
  glRasterPos2f(72, 10);
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, image);
  /* Each bitmap followed by a draw: Mesa draws the bitmaps it gathers with
   * the state of the draw that flushes them (glint does not follow that). */
  glColor3f(1, 1, 0);
  glRasterPos2f(104, 10);
  glBitmap(16, 16, 0, 0, 0, 0, &bitmap[0][0]);
  glRectf(100, 28, 104, 30);
  glSampleCoverage(0.3f, GL_FALSE);
  glRasterPos2f(136, 10);
  glBitmap(16, 16, 0, 0, 0, 0, &bitmap[0][0]);
  glRectf(132, 28, 136, 30);
  glDisable(GL_SAMPLE_COVERAGE);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_MULTISAMPLE);
  glutInitWindowSize(320, 104);
  glutCreateWindow("multisample_coverage");
  make_data();
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glSampleCoverage(0.1f, GL_TRUE);
  glEndList();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
