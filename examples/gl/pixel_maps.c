/* Pixel transfer on glDrawPixels: scale and bias per channel
 * (glPixelTransferf), the colour maps GL_PIXEL_MAP_R_TO_R .. A_TO_A with
 * GL_MAP_COLOR (a 256-entry inverting map, a 2-entry threshold and an
 * 8-step posterising map, set with glPixelMapfv, glPixelMapuiv and
 * glPixelMapusv), a GL_COLOR_INDEX image turned into colours by the
 * I_TO_R/G/B/A maps, and glPushAttrib(GL_PIXEL_MODE_BIT) restoring the
 * transfer state for the last, plain copy.
 *
 * Two things are left out because Mesa's llvmpipe does not do them as GL
 * says (docs/opengl.md): it looks blue and alpha up in the image instead of
 * the B_TO_B and A_TO_A maps, so the mapped images here have no blue; and
 * it ignores GL_INDEX_SHIFT and GL_INDEX_OFFSET in glDrawPixels. */
#include <GL/glut.h>

#define N 32
static GLubyte ramp[N][N][3];
static GLubyte indices[N][N];

static void draw_at(int x, int y) {
  glRasterPos2i(x, y);
  glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_BYTE, ramp);
}

static void display(void) {
  GLfloat invert[256], threshold[2] = {0.1f, 0.9f};
  GLuint posterise[8];
  GLushort index_red[16], index_green[16], index_blue[16], index_alpha[16];
  int i, j;
  for (j = 0; j < N; j++)
    for (i = 0; i < N; i++) {
      ramp[j][i][0] = (GLubyte)(i * 8);
      ramp[j][i][1] = (GLubyte)(j * 8);
      ramp[j][i][2] = (GLubyte)(i < 16 ? 0 : (i + j) * 4);
      indices[j][i] = (GLubyte)((i / 4) + (j / 8) * 8);
    }
  for (i = 0; i < 256; i++) invert[i] = 1.0f - i / 255.0f;
  for (i = 0; i < 8; i++) posterise[i] = (GLuint)(i * (4294967295.0 / 7));
  for (i = 0; i < 16; i++) {
    index_red[i] = (GLushort)(i * 4369);
    index_green[i] = (GLushort)((15 - i) * 4369);
    index_blue[i] = (GLushort)((i & 3) * 21845);
    index_alpha[i] = 65535;
  }
  glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

  draw_at(4, 4);
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.3f);
  glPixelTransferf(GL_BLUE_SCALE, 2.0f);
  glPixelTransferf(GL_BLUE_BIAS, -0.4f);
  draw_at(40, 4);

  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  glPixelTransferf(GL_BLUE_SCALE, 1.0f);
  glPixelTransferf(GL_BLUE_BIAS, 0.0f);
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, invert);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, threshold);
  glPixelMapuiv(GL_PIXEL_MAP_R_TO_R, 8, posterise);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, N);
  glRasterPos2i(76, 4);
  glDrawPixels(N / 2, N, GL_RGB, GL_UNSIGNED_BYTE, ramp); /* the half without blue */
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, invert);
  glPixelTransferf(GL_RED_SCALE, 0.5f); /* scale and bias come before the maps */
  glPixelTransferf(GL_RED_BIAS, 0.25f);
  glRasterPos2i(112, 4);
  glDrawPixels(N / 2, N, GL_RGB, GL_UNSIGNED_BYTE, ramp);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);

  glPixelMapusv(GL_PIXEL_MAP_I_TO_R, 16, index_red);
  glPixelMapusv(GL_PIXEL_MAP_I_TO_G, 16, index_green);
  glPixelMapusv(GL_PIXEL_MAP_I_TO_B, 16, index_blue);
  glPixelMapusv(GL_PIXEL_MAP_I_TO_A, 16, index_alpha);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glRasterPos2i(4, 40);
  glDrawPixels(N, N, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_RED_BIAS, 0.0f);
  glPixelZoom(1.0f, -1.0f);
  glRasterPos2i(40, 72);
  glDrawPixels(N, N, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices);
  glPopAttrib(); /* GL_PIXEL_MODE_BIT holds the zoom too */
  draw_at(76, 40); /* the transfer state as before the push: a plain copy */
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0, w, 0, h);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(150, 80);
  glutCreateWindow("pixel_maps");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
