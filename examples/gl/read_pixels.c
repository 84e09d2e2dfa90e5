/* glReadPixels round trips: a smooth-shaded scene read back in every format
 * (GL_RGBA, GL_RGB, GL_BGR(A), single channels, luminance with alpha) and
 * type (bytes, shorts, ints, floats, the 1.2 packed types), each drawn again
 * with glDrawPixels in the same format and type beside the original; a read
 * into a larger image with GL_PACK_ROW_LENGTH, GL_PACK_SKIP_PIXELS/ROWS and
 * GL_PACK_ALIGNMENT drawn back through the same
 * unpack state; the depth buffer read as floats and shown as luminance;
 * and a read with GL_RED_SCALE and a colour map applied. */
#include <GL/glut.h>
#include <string.h>

#define S 24
static GLubyte buffer[4 * 64 * 64 * 4];

static void scene(void) {
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_TRIANGLES);
  /* Colours whose R + G + B stays below 1, so that luminance is not clamped. */
  glColor4f(0.6f, 0.3f, 0, 1); glVertex3f(0, 0, -0.9f);
  glColor4f(0, 0.6f, 0.3f, 0.5f); glVertex3f(S, 2, 0.9f);
  glColor4f(0.2f, 0, 0.7f, 0.8f); glVertex3f(4, S, 0.0f);
  glEnd();
  glDisable(GL_DEPTH_TEST);
}

static void round_trip(int x, int y, GLenum format, GLenum type) {
  memset(buffer, 0, sizeof buffer);
  glReadPixels(0, 0, S, S, format, type, buffer);
  glRasterPos2i(x, y);
  glDrawPixels(S, S, format, type, buffer);
}

static void display(void) {
  static const GLenum formats[] = {GL_RGBA, GL_RGB, GL_BGR, GL_BGRA, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA,
                                   GL_LUMINANCE, GL_LUMINANCE_ALPHA};
  static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT,
                                 GL_FLOAT};
  static const GLenum packed_rgba[] = {GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_5_5_5_1,
                                       GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8_REV,
                                       GL_UNSIGNED_INT_10_10_10_2};
  static GLfloat depth[S * S];
  static GLfloat ramp[2] = {0.0f, 1.0f};
  unsigned f, t;
  glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  scene();
  for (f = 0; f < sizeof formats / sizeof formats[0]; f++)
    round_trip(S + 2 + (int)f * (S + 1), 0, formats[f], GL_UNSIGNED_BYTE);
  for (t = 0; t < sizeof types / sizeof types[0]; t++) {
    round_trip((int)t * (S + 1), S + 2, GL_RGBA, types[t]);
    round_trip((int)t * (S + 1), 2 * (S + 2), GL_LUMINANCE_ALPHA, types[t]);
  }
  for (t = 0; t < sizeof packed_rgba / sizeof packed_rgba[0]; t++)
    round_trip((int)t * (S + 1), 3 * (S + 2), t % 2 ? GL_BGRA : GL_RGBA, packed_rgba[t]);
  round_trip(5 * (S + 1), 3 * (S + 2), GL_RGB, GL_UNSIGNED_BYTE_3_3_2);
  round_trip(6 * (S + 1), 3 * (S + 2), GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV);

  /* Packing into a 40-pixel-wide image from (3, 2), 8-byte rows. */
  glPixelStorei(GL_PACK_ROW_LENGTH, 40);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
  glPixelStorei(GL_PACK_SKIP_ROWS, 2);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 40);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  round_trip(7 * (S + 1), S + 2, GL_RGB, GL_UNSIGNED_SHORT);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

  /* The depth buffer as an image. */
  glReadPixels(0, 0, S, S, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  glRasterPos2i(7 * (S + 1), 2 * (S + 2));
  glDrawPixels(S, S, GL_LUMINANCE, GL_FLOAT, depth);

  /* Transfer operations apply to reads too. */
  glPixelTransferf(GL_RED_SCALE, 0.25f);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, ramp);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glReadPixels(0, 0, S, S, GL_RGBA, GL_UNSIGNED_BYTE, buffer);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glRasterPos2i(7 * (S + 1), 3 * (S + 2));
  glDrawPixels(S, S, GL_RGBA, GL_UNSIGNED_BYTE, buffer);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGBA | GLUT_DEPTH | GLUT_ALPHA);
  glutInitWindowSize(11 * (S + 1) + 4, 4 * (S + 2));
  glutCreateWindow("read_pixels");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
