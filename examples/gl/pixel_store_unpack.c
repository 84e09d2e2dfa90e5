/* glPixelStore's unpack state on glDrawPixels and glBitmap: a sub-image
 * cut out of a larger one with GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS
 * and GL_UNPACK_SKIP_ROWS; RGB rows of odd width under alignments 1, 2, 4
 * and 8 (each image laid out for its alignment); 16-bit components with
 * GL_UNPACK_SWAP_BYTES; a bitmap read GL_UNPACK_LSB_FIRST with skipped
 * pixels; the 1.2 formats and packed types (GL_BGR, GL_BGRA, 5_6_5,
 * 4_4_4_4_REV, 8_8_8_8, 2_10_10_10_REV); luminance, alpha and single
 * channels from signed bytes, shorts, ints and floats. */
#include <GL/glut.h>
#include <string.h>

#define BIG 40
static GLubyte big[BIG][BIG][4];

static GLubyte value(int i, int j, int k) { return (GLubyte)((i * 37 + j * 11 + k * 90) & 255); }

static void make_big(void) {
  int i, j, k;
  for (j = 0; j < BIG; j++)
    for (i = 0; i < BIG; i++)
      for (k = 0; k < 4; k++) big[j][i][k] = k == 3 ? 255 : value(i, j, k);
}

static void reset_unpack(void) {
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
}

/* An odd-width RGB image laid out for `alignment`. */
static void draw_aligned(int x, int alignment) {
  static GLubyte buffer[16 * 64];
  const int w = 13, h = 9, stride = (w * 3 + alignment - 1) / alignment * alignment;
  int i, j;
  memset(buffer, 0xEE, sizeof buffer);
  for (j = 0; j < h; j++)
    for (i = 0; i < w; i++) {
      buffer[j * stride + i * 3 + 0] = value(i, j, 0);
      buffer[j * stride + i * 3 + 1] = (GLubyte)(alignment * 30);
      buffer[j * stride + i * 3 + 2] = value(i, j, 2);
    }
  glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
  glRasterPos2i(x, 60);
  glDrawPixels(w, h, GL_RGB, GL_UNSIGNED_BYTE, buffer);
}

static void display(void) {
  static GLushort wide[10][10][3];
  static GLubyte bits[8 * 4];
  static GLubyte bgr[8][8][3];
  static GLushort rgb565[8][8], rgba4444[8][8];
  static GLuint rgba8888[8][8], rgb10a2[8][8];
  static GLbyte signed_bytes[8][8];
  static GLshort shorts[8][8][2];
  static GLint ints[8][8];
  static GLfloat floats[8][8];
  int i, j;
  glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  reset_unpack();

  /* A 14 x 10 window into the 40 x 40 image, from column 5 and row 7. */
  glPixelStorei(GL_UNPACK_ROW_LENGTH, BIG);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 7);
  glRasterPos2i(4, 4);
  glDrawPixels(14, 10, GL_RGBA, GL_UNSIGNED_BYTE, big);
  reset_unpack();
  glRasterPos2i(24, 4);
  glDrawPixels(BIG, BIG, GL_RGBA, GL_UNSIGNED_BYTE, big);

  draw_aligned(70, 1);
  draw_aligned(86, 2);
  draw_aligned(102, 4);
  draw_aligned(118, 8);
  reset_unpack();

  /* Big-endian 16-bit components. */
  for (j = 0; j < 10; j++)
    for (i = 0; i < 10; i++) {
      const GLushort v[3] = {(GLushort)(i * 6500), (GLushort)(j * 6500), 40000};
      int k;
      for (k = 0; k < 3; k++) wide[j][i][k] = (GLushort)((v[k] >> 8) | (v[k] << 8));
    }
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  glRasterPos2i(70, 4);
  glDrawPixels(10, 10, GL_RGB, GL_UNSIGNED_SHORT, wide);
  reset_unpack();

  /* A bitmap read least significant bit first, from its third pixel. */
  for (i = 0; i < (int)sizeof bits; i++) bits[i] = (GLubyte)(i * 29 + 0x81);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glColor3f(1.0f, 0.8f, 0.1f);
  glRasterPos2i(90, 4);
  glBitmap(20, 8, 0, 0, 0, 0, bits);
  reset_unpack();
  glRasterPos2i(90, 20);
  glBitmap(16, 8, 0, 0, 0, 0, bits);

  for (j = 0; j < 8; j++)
    for (i = 0; i < 8; i++) {
      bgr[j][i][0] = (GLubyte)(i * 32);
      bgr[j][i][1] = (GLubyte)(j * 32);
      bgr[j][i][2] = 200;
      rgb565[j][i] = (GLushort)((i * 4) << 11 | (j * 8) << 5 | 16);
      rgba4444[j][i] = (GLushort)(i * 2 | (j * 2) << 4 | 12 << 8 | 15 << 12);
      rgba8888[j][i] = (GLuint)(i * 32) << 24 | (GLuint)(j * 32) << 16 | 0x80u << 8 | 0xffu;
      rgb10a2[j][i] = (GLuint)(i * 128) | (GLuint)(j * 128) << 10 | 700u << 20 | 3u << 30;
      signed_bytes[j][i] = (GLbyte)(i * 18 - 20);
      shorts[j][i][0] = (GLshort)(j * 4600);
      shorts[j][i][1] = (GLshort)(32767 - i * 3000);
      ints[j][i] = (GLint)(i * 300000000);
      floats[j][i] = (float)(i + j) / 14.0f;
    }
  glRasterPos2i(140, 4);
  glDrawPixels(8, 8, GL_BGR, GL_UNSIGNED_BYTE, bgr);
  glRasterPos2i(150, 4);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, rgb565);
  glRasterPos2i(160, 4);
  glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4_REV, rgba4444);
  glRasterPos2i(170, 4);
  glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, rgba8888);
  glRasterPos2i(180, 4);
  glDrawPixels(8, 8, GL_BGRA, GL_UNSIGNED_INT_2_10_10_10_REV, rgb10a2);
  glRasterPos2i(140, 20);
  glDrawPixels(8, 8, GL_LUMINANCE, GL_BYTE, signed_bytes);
  glRasterPos2i(150, 20);
  glDrawPixels(8, 8, GL_LUMINANCE_ALPHA, GL_SHORT, shorts);
  glRasterPos2i(160, 20);
  glDrawPixels(8, 8, GL_GREEN, GL_INT, ints);
  glRasterPos2i(170, 20);
  glDrawPixels(8, 8, GL_BLUE, GL_FLOAT, floats);
  glRasterPos2i(180, 20);
  glDrawPixels(8, 8, GL_RED, GL_UNSIGNED_BYTE, bgr);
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
  glutInitWindowSize(200, 80);
  glutCreateWindow("pixel_store_unpack");
  make_big();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
