/* glPixelZoom: one small image drawn at zoom 1, enlarged by 3 and by 2.5 x
 * 1.5 (which pixels a zoomed pixel covers), mirrored by negative zooms in
 * x, y and both (the image then lies left of and below the raster
 * position), shrunk by 0.5, and partly outside the window on the left and
 * bottom through a valid raster position near the edge. The last copy is
 * drawn with the depth test on, behind a rectangle, and blended. */
#include <GL/glut.h>
#include <stddef.h>

#define N 12
static GLubyte image[N][N][4];

static void make_image(void) {
  int i, j;
  for (j = 0; j < N; j++) {
    for (i = 0; i < N; i++) {
      image[j][i][0] = (GLubyte)(i * 21);
      image[j][i][1] = (GLubyte)(j * 21);
      image[j][i][2] = (GLubyte)(((i + j) & 1) ? 255 : 60);
      image[j][i][3] = (GLubyte)(i < N / 2 ? 255 : 128);
    }
  }
  image[0][0][0] = image[0][0][1] = image[0][0][2] = 255; /* mark the first pixel */
}

static void draw_at(float x, float y, float zx, float zy) {
  glRasterPos2f(x, y);
  glPixelZoom(zx, zy);
  glDrawPixels(N, N, GL_RGBA, GL_UNSIGNED_BYTE, image);
}

static void display(void) {
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_at(4, 4, 1, 1);
  draw_at(24, 4, 3, 3);
  draw_at(70, 4, 2.5f, 1.5f);
  draw_at(140, 40, -2, 2);
  draw_at(150, 40, 2, -2);
  draw_at(220, 60, -1.5f, -1.5f);
  draw_at(10, 120, 0.5f, 0.5f);
  draw_at(20.4f, 140.6f, 1.75f, 2.25f);
  glRasterPos2f(2, 2);
  glBitmap(0, 0, 0, 0, -8, -6, NULL); /* a valid raster position outside the window */
  glPixelZoom(2, 2);
  glDrawPixels(N, N, GL_RGBA, GL_UNSIGNED_BYTE, image);

  glEnable(GL_DEPTH_TEST);
  glColor3f(0.9f, 0.9f, 0.2f);
  glRectf(150, 150, 190, 170); /* at depth 0.5 (z = 0) */
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glRasterPos3f(140, 140, -0.5f); /* behind the rectangle */
  glPixelZoom(4, 3);
  glDrawPixels(N, N, GL_RGBA, GL_UNSIGNED_BYTE, image);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glPixelZoom(1, 1);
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
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(240, 200);
  glutCreateWindow("pixel_zoom");
  make_image();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
