/* A Mandelbrot set computed into an RGB image and drawn with glDrawPixels
 * every frame, as course programs do: the image fills the window at the
 * raster position (0, 0) under gluOrtho2D, and each frame zooms in a step
 * (a timer posts the redisplay). The second pass draws a small thumbnail of
 * the whole set in the corner from GL_RGBA bytes with an alignment of 1. */
#include <GL/glut.h>

#define W 240
#define H 180
static GLubyte image[H][W][3];
static GLubyte thumb[45][60][4];
static double centre_x = -0.745, centre_y = 0.11, span = 3.0;

static int escape(double cx, double cy, int limit) {
  double x = 0, y = 0;
  int n = 0;
  while (n < limit && x * x + y * y < 4.0) {
    const double t = x * x - y * y + cx;
    y = 2 * x * y + cy;
    x = t;
    n++;
  }
  return n;
}

static void compute(void) {
  int i, j;
  for (j = 0; j < H; j++) {
    for (i = 0; i < W; i++) {
      const double cx = centre_x + (i - W / 2) * span / W, cy = centre_y + (j - H / 2) * span / W;
      const int n = escape(cx, cy, 200);
      image[j][i][0] = (GLubyte)(n == 200 ? 0 : (n * 9) % 256);
      image[j][i][1] = (GLubyte)(n == 200 ? 0 : (n * 4) % 256);
      image[j][i][2] = (GLubyte)(n == 200 ? 0 : 255 - (n * 13) % 256);
    }
  }
  for (j = 0; j < 45; j++) {
    for (i = 0; i < 60; i++) {
      const int n = escape(-0.5 + (i - 30) * 3.0 / 60, (j - 22) * 3.0 / 60, 60);
      thumb[j][i][0] = thumb[j][i][1] = thumb[j][i][2] = (GLubyte)(n == 60 ? 255 : n * 4);
      thumb[j][i][3] = 255;
    }
  }
}

static void display(void) {
  compute();
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glRasterPos2i(0, 0);
  glDrawPixels(W, H, GL_RGB, GL_UNSIGNED_BYTE, image);
  glRasterPos2i(W - 64, H - 49);
  glDrawPixels(60, 45, GL_RGBA, GL_UNSIGNED_BYTE, thumb);
  glutSwapBuffers();
}

static void step(int value) {
  span *= 0.6;
  glutPostRedisplay();
  glutTimerFunc(100, step, value + 1);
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
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(W, H);
  glutCreateWindow("mandelbrot_drawpixels");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutTimerFunc(100, step, 0);
  glutMainLoop();
  return 0;
}
